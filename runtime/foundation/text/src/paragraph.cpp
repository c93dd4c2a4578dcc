#include "text/paragraph.h"

#include "text/text_boundaries.h"

#include <algorithm>

namespace glint {
namespace {

// The line without the spaces and the newline its break opportunity ends with.
std::string_view trimmedEnd(std::string_view line) {
    const std::size_t last = line.find_last_not_of(" \t\r\n");
    return last == std::string_view::npos ? std::string_view{} : line.substr(0, last + 1);
}

}  // namespace

Paragraph setParagraph(FontLibrary& fonts, std::string_view utf8, float maxWidth, const ParagraphStyle& style) {
    Paragraph paragraph;
    paragraph.rightToLeft = isRightToLeftParagraph(utf8);
    const ShapedText metrics = fonts.shape("", style.pixelSize, style.weight);
    paragraph.ascent = metrics.ascent;
    paragraph.descent = metrics.descent;
    paragraph.lineAdvance = style.lineHeight * (metrics.ascent + metrics.descent);
    if (style.maxLines == 1) {
        paragraph.lines.push_back({fonts.shapeFitting(utf8, style.pixelSize, style.weight, maxWidth), 0, utf8.size()});
        paragraph.width = paragraph.lines.front().shaped.width;
        return paragraph;
    }
    const auto shape = [&](std::string_view text) {
        return fonts.shape(text, style.pixelSize, style.weight, paragraph.rightToLeft);
    };
    const std::vector<LineBreak> breaks = lineBreaks(utf8);
    std::size_t start = 0, nextBreak = 0;
    while (start < utf8.size()) {
        // The furthest break opportunity whose line fits; the first one always, when nothing fits. All of the text
        // up to the next newline is tried first, which sets an unbounded width's lines with one shaping each.
        std::size_t end = start;
        ShapedText shaped;
        std::size_t hard = nextBreak;
        while (hard + 1 < breaks.size() && (breaks[hard].offset <= start || !breaks[hard].mandatory)) ++hard;
        ShapedText whole = shape(trimmedEnd(utf8.substr(start, breaks[hard].offset - start)));
        const bool wholeFits = whole.width <= maxWidth;
        if (wholeFits) {
            end = breaks[hard].offset;
            shaped = std::move(whole);
            nextBreak = hard + 1;
        }
        for (std::size_t i = nextBreak; !wholeFits && i < breaks.size(); ++i) {
            if (breaks[i].offset <= start) continue;
            ShapedText candidate = shape(trimmedEnd(utf8.substr(start, breaks[i].offset - start)));
            if (candidate.width > maxWidth && end > start) break;
            if (candidate.width > maxWidth) {
                // A word wider than the line: as many of its grapheme clusters as fit, at least one.
                const std::string_view word = utf8.substr(start, breaks[i].offset - start);
                const std::vector<std::size_t> clusters = graphemeBoundaries(word);
                end = start + clusters[1];
                shaped = shape(word.substr(0, clusters[1]));
                for (std::size_t c = 2; c < clusters.size(); ++c) {
                    ShapedText longer = shape(word.substr(0, clusters[c]));
                    if (longer.width > maxWidth) break;
                    end = start + clusters[c];
                    shaped = std::move(longer);
                }
                if (end == breaks[i].offset) nextBreak = i + 1;
                break;
            }
            end = breaks[i].offset;
            shaped = std::move(candidate);
            nextBreak = i + 1;
            if (breaks[i].mandatory) break;
        }
        const std::string_view shown = trimmedEnd(utf8.substr(start, end - start));
        const bool lastAllowed = style.maxLines > 0 && paragraph.lines.size() + 1 == static_cast<std::size_t>(style.maxLines);
        if (lastAllowed && !trimmedEnd(utf8.substr(end)).empty()) {
            shaped = fonts.shapeEllipsised(shown, style.pixelSize, style.weight, maxWidth, paragraph.rightToLeft);
        }
        paragraph.width = std::max(paragraph.width, shaped.width);
        paragraph.lines.push_back({std::move(shaped), start, start + shown.size()});
        start = end;
        if (lastAllowed) break;
    }
    return paragraph;
}

}  // namespace glint
