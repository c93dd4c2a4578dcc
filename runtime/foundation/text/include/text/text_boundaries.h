#pragma once
// Where a caret may stand in UTF-8 text and where words begin and end, by Unicode's text segmentation (UAX #29,
// through ICU): a grapheme cluster is what a reader sees as one character (e + a combining acute, a flag, a
// family emoji joined by ZWJs), and the caret never stands inside one.
#include <cstddef>
#include <string_view>
#include <vector>

namespace glint {

// The byte offsets between grapheme clusters, in order: 0 first and utf8.size() last (so empty text has {0}).
// A byte of malformed UTF-8 is a cluster of its own.
std::vector<std::size_t> graphemeBoundaries(std::string_view utf8);

// The words of `utf8` as [begin, end) byte offsets, in order: runs of letters, digits and marks (UAX #29's word
// boundaries, keeping only the segments that hold a letter or a digit), which double-click selects and
// Control+arrow jumps between.
struct WordSpan {
    std::size_t begin = 0;
    std::size_t end = 0;
    bool operator==(const WordSpan&) const = default;
};
std::vector<WordSpan> wordSpans(std::string_view utf8);

// Where a line may end in `utf8` by Unicode's line breaking (UAX #14, ICU): the byte offset after each break
// opportunity (after the spaces that follow a word), in order, utf8.size() last; `mandatory` after a newline,
// which ends the line whatever follows.
struct LineBreak {
    std::size_t offset = 0;
    bool mandatory = false;
    bool operator==(const LineBreak&) const = default;
};
std::vector<LineBreak> lineBreaks(std::string_view utf8);

// Whether the line's first strong character is right-to-left (Hebrew, Arabic): the paragraph direction that
// FontLibrary::shape lays the runs out in.
bool isRightToLeftParagraph(std::string_view utf8);

}  // namespace glint
