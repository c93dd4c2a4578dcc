#include "markup/source_text.h"

#include <algorithm>

namespace glint::markup {

SourceText::SourceText(std::string fileName, std::string text) : fileName_(std::move(fileName)), text_(std::move(text)) {
    lineStarts_.push_back(0);
    for (std::size_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '\n') lineStarts_.push_back(i + 1);
    }
}

SourcePosition SourceText::positionOf(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto next = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    const std::size_t lineIndex = static_cast<std::size_t>(next - lineStarts_.begin()) - 1;
    return {static_cast<int>(lineIndex) + 1, static_cast<int>(offset - lineStarts_[lineIndex]) + 1};
}

std::string_view SourceText::lineText(int line) const {
    if (line < 1 || static_cast<std::size_t>(line) > lineStarts_.size()) return {};
    const std::size_t start = lineStarts_[static_cast<std::size_t>(line) - 1];
    std::size_t end = text_.find('\n', start);
    if (end == std::string::npos) end = text_.size();
    if (end > start && text_[end - 1] == '\r') --end;
    return std::string_view(text_).substr(start, end - start);
}

std::size_t SourceText::offsetOfLine(int line) const {
    if (line < 1) return 0;
    if (static_cast<std::size_t>(line) > lineStarts_.size()) return text_.size();
    return lineStarts_[static_cast<std::size_t>(line) - 1];
}

}  // namespace glint::markup
