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

struct SyntaxNote {
    std::size_t offset = 0;
    std::string message;
};

struct SyntaxError {
    std::size_t offset = 0;
    std::string message;
    std::vector<SyntaxNote> notes;  // where the element a closing tag should have closed was opened
};

// Text that replaces `length` bytes at `offset` to make the file well-formed: the closing tags an element left
// open needs, in place of a closing tag that does not match. It holds as many newlines as it replaces, so every
// line keeps its number.
struct TextRepair {
    std::size_t offset = 0;
    std::size_t length = 0;
    std::string replacement;
};

struct ScanResult {
    std::vector<ScannedTag> startTags;  // in document order, as tinyxml2 visits elements depth-first
    // Errors in document order. Tags that do not pair up (a closing tag that does not match, an element never
    // closed, a closing tag with nothing open) are repaired and the scan goes on, as it does past a bad character
    // or reference; any other broken structure ends the scan at its first error (`complete` is then false).
    std::vector<SyntaxError> errors;
    std::vector<TextRepair> repairs;  // in text order
    bool complete = true;
};

// The text with every repair made: what tinyxml2 can build a document of when the scan was complete.
std::string repairedText(std::string_view text, const std::vector<TextRepair>& repairs);

ScanResult scanXml(std::string_view text);

}  // namespace glint::markup
