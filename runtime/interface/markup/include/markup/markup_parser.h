#pragma once
// One file's text to markup nodes: tinyxml2 builds the document, xml_scanner supplies the byte offset of every
// start tag and attribute, and each syntax error becomes a diagnostic at its exact place.
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"

#include <optional>
#include <vector>

namespace glint::markup {

// The top level of a file: comments around the one root element.
struct MarkupDocument {
    std::vector<MarkupNode> nodes;

    const MarkupNode& root() const;
    MarkupNode& root();
};

// Every syntax error goes to `sink`. Tags that do not pair up (a closing tag that does not match, an element never
// closed) are repaired and the document still comes back, to be checked further; any other syntax error gives
// nothing.
std::optional<MarkupDocument> parseMarkup(const SourceFile& file, DiagnosticSink& sink);

}  // namespace glint::markup
