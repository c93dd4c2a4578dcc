#pragma once
// Canonical markup (`glint fmt`): an XML declaration, one element per line indented by two spaces, attributes in
// the order written with double quotes and the XML escapes, lines past 120 columns wrapped with the attributes
// aligned, comments kept, a blank line between two nodes kept as one. Formatting a formatted file changes nothing,
// and the result builds the same tree.
#include <glint/Diagnostic.h>

#include "markup/markup_parser.h"

#include <optional>
#include <string>
#include <vector>

namespace glint::markup {

std::string formatMarkup(const MarkupDocument& document);

// Parses `text` and formats it; nothing, with the syntax error in `diagnostics`, when it is not well-formed.
// Only the syntax is checked: includes stay includes, and the file need not be a valid UI.
std::optional<std::string> formatMarkupText(const std::string& fileName, std::string text,
                                            std::vector<Diagnostic>& diagnostics);

}  // namespace glint::markup
