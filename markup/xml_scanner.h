#pragma once
// A small XML tokenizer that tinyxml2 lacks: it records where each start tag and attribute sits, and finds the
// exact position of a syntax error. tinyxml2 still builds the document; this only supplies positions.
#include <cstddef>
#include <optional>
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
    std::optional<SyntaxError> error;   // the first problem, if any
};

ScanResult scanXml(std::string_view text);

}  // namespace glint::markup
