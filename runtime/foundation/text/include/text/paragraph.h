#pragma once
// Text set as a paragraph of lines: broken at Unicode's line break opportunities (UAX #14, ICU) to fit a width,
// each line shaped by HarfBuzz in the paragraph's direction, and cut with an ellipsis after its last allowed line.
// What layout measures a wrapping label by and what the renderer draws are both this one setting.
#include "text/font_library.h"

#include <cstddef>
#include <string_view>
#include <vector>

namespace glint {

struct ParagraphStyle {
    int pixelSize = 16;
    FontWeight weight = FontWeight::Bold;
    // 1: one line, cut with an ellipsis where it is wider than the width; 0: as many lines as the text needs;
    // otherwise at most that many, the last cut with an ellipsis when text is left over.
    int maxLines = 1;
    float lineHeight = 1.0f;  // baseline to baseline, in the font's own line heights (its ascent plus descent)
};

struct ParagraphLine {
    ShapedText shaped;      // the line's glyphs, its ellipsis included; their clusters count from `begin`
    std::size_t begin = 0;  // the bytes of the text it shows, without the spaces or newline that end it
    std::size_t end = 0;
};

struct Paragraph {
    std::vector<ParagraphLine> lines;
    bool rightToLeft = false;  // the paragraph's direction, by its first strong character
    float width = 0.0f;        // the widest line's advance
    float lineAdvance = 0.0f;  // baseline to baseline
    float ascent = 0.0f, descent = 0.0f;  // the font's, at the size
    // Each line takes lineAdvance, its glyphs centred in it as a single line is in the font's own line height.
    float height() const { return lineAdvance * static_cast<float>(lines.size()); }
};

// Sets `utf8` in lines no wider than `maxWidth` pixels. A line ends at the last break opportunity that fits (its
// trailing spaces hang past the width), at a newline, or, for a word wider than the whole width, at the last
// grapheme cluster that fits (at least one). With maxLines 1 the text is the one line shapeFitting gives.
Paragraph setParagraph(FontLibrary& fonts, std::string_view utf8, float maxWidth, const ParagraphStyle& style);

}  // namespace glint
