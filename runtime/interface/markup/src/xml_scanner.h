#pragma once
// A small XML tokenizer that tinyxml2 lacks: it records where each start tag and attribute sits, and finds the
// exact position of every well-formedness error, including those tinyxml2 lets through (invalid UTF-8, control
// characters, '--' inside a comment, a '&' that begins no reference). tinyxml2 still builds the document; this
// only supplies positions and the verdict.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace glint::markup {

struct ScannedAttribute {
    std::string name;
    std::size_t nameOffset = 0;
    std::size_t valueOffset = 0;  // first byte inside the quotes
};

struct ScannedTag {
    std::string name;
    std::size_t offset = 0;  // the '<'
    std::vector<ScannedAttribute> attributes;

    const ScannedAttribute* attribute(std::string_view attributeName) const;
};

struct SyntaxError {
    std::size_t offset = 0;
    std::string message;
};

struct ScanResult {
    std::vector<ScannedTag> startTags;  // in document order, as tinyxml2 visits elements depth-first
    // Errors in document order. A broken structure (a tag left open, a mismatched end tag) ends the scan at its
    // first error; a bad character or reference does not, so every one of those before it is reported.
    std::vector<SyntaxError> errors;
};

ScanResult scanXml(std::string_view text);

}  // namespace glint::markup
