#pragma once
// A markup file's text with the positions of its lines, so byte offsets become line:column pairs.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace glint::markup {

struct SourcePosition {
    int line = 1;    // 1-based
    int column = 1;  // 1-based, in bytes
};

class SourceText {
public:
    SourceText(std::string fileName, std::string text);

    const std::string& fileName() const { return fileName_; }
    const std::string& text() const { return text_; }
    SourcePosition positionOf(std::size_t offset) const;
    std::string_view lineText(int line) const;  // without the line break; empty outside the file
    std::size_t offsetOfLine(int line) const;   // the first byte of a line; the end of the text past the last

private:
    std::string fileName_;
    std::string text_;
    std::vector<std::size_t> lineStarts_;
};

}  // namespace glint::markup
