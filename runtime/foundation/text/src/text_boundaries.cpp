#include "text/text_boundaries.h"

#include <unicode/ubidi.h>
#include <unicode/ubrk.h>
#include <unicode/utext.h>
#include <unicode/utf16.h>
#include <unicode/utf8.h>

#include <cstdint>

#include <memory>

namespace glint {
namespace {

struct BreakIteratorCloser {
    void operator()(UBreakIterator* iterator) const { ubrk_close(iterator); }
};
struct TextCloser {
    void operator()(UText* text) const { utext_close(text); }
};

// A break iterator over the UTF-8 bytes themselves (utext_openUTF8), so that its offsets are byte offsets.
struct Segmenter {
    std::unique_ptr<UText, TextCloser> text;
    std::unique_ptr<UBreakIterator, BreakIteratorCloser> iterator;

    Segmenter(UBreakIteratorType type, std::string_view utf8) {
        UErrorCode status = U_ZERO_ERROR;
        text.reset(utext_openUTF8(nullptr, utf8.data(), static_cast<int64_t>(utf8.size()), &status));
        if (U_FAILURE(status)) return;
        iterator.reset(ubrk_open(type, "", nullptr, 0, &status));
        if (U_FAILURE(status)) return;
        ubrk_setUText(iterator.get(), text.get(), &status);
        if (U_FAILURE(status)) iterator.reset();
    }
};

}  // namespace

std::vector<std::size_t> graphemeBoundaries(std::string_view utf8) {
    std::vector<std::size_t> boundaries{0};
    if (utf8.empty()) return boundaries;
    Segmenter segmenter(UBRK_CHARACTER, utf8);
    if (!segmenter.iterator) {
        // ICU could not start (no data): every byte is a boundary, which at least never loses text.
        for (std::size_t i = 1; i <= utf8.size(); ++i) boundaries.push_back(i);
        return boundaries;
    }
    for (int32_t at = ubrk_next(segmenter.iterator.get()); at != UBRK_DONE; at = ubrk_next(segmenter.iterator.get())) {
        boundaries.push_back(static_cast<std::size_t>(at));
    }
    if (boundaries.back() != utf8.size()) boundaries.push_back(utf8.size());
    return boundaries;
}

std::vector<WordSpan> wordSpans(std::string_view utf8) {
    std::vector<WordSpan> words;
    if (utf8.empty()) return words;
    Segmenter segmenter(UBRK_WORD, utf8);
    if (!segmenter.iterator) return words;
    UBreakIterator* iterator = segmenter.iterator.get();
    int32_t begin = ubrk_first(iterator);
    for (int32_t end = ubrk_next(iterator); end != UBRK_DONE; begin = end, end = ubrk_next(iterator)) {
        // The rule status of a segment says what it holds: UBRK_WORD_NONE for spaces and punctuation.
        if (ubrk_getRuleStatus(iterator) != UBRK_WORD_NONE) {
            words.push_back({static_cast<std::size_t>(begin), static_cast<std::size_t>(end)});
        }
    }
    return words;
}

std::vector<LineBreak> lineBreaks(std::string_view utf8) {
    std::vector<LineBreak> breaks;
    if (utf8.empty()) return breaks;
    Segmenter segmenter(UBRK_LINE, utf8);
    if (segmenter.iterator) {
        UBreakIterator* iterator = segmenter.iterator.get();
        for (int32_t at = ubrk_next(iterator); at != UBRK_DONE; at = ubrk_next(iterator)) {
            // The rule status of the segment ending here: UBRK_LINE_HARD after a line separator.
            const int32_t status = ubrk_getRuleStatus(iterator);
            breaks.push_back({static_cast<std::size_t>(at), status >= UBRK_LINE_HARD && status < UBRK_LINE_HARD_LIMIT});
        }
    }
    if (breaks.empty() || breaks.back().offset != utf8.size()) breaks.push_back({utf8.size(), false});
    return breaks;
}

bool isRightToLeftParagraph(std::string_view utf8) {
    // ubidi_getBaseDirection reads UTF-16; the first strong character is all it needs, so only the text up to it is
    // converted, a code point at a time.
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(utf8.data());
    const int32_t length = static_cast<int32_t>(utf8.size());
    for (int32_t at = 0; at < length;) {
        UChar32 c = 0;
        U8_NEXT(bytes, at, length, c);
        if (c < 0) continue;
        UChar units[2];
        int32_t count = 0;
        U16_APPEND_UNSAFE(units, count, c);
        const UBiDiDirection direction = ubidi_getBaseDirection(units, count);
        if (direction == UBIDI_RTL) return true;
        if (direction == UBIDI_LTR) return false;
    }
    return false;
}

}  // namespace glint
