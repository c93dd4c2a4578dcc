#pragma once
// Single-line text editing as value operations: a text with a caret and the anchor a selection runs from, both
// byte offsets at grapheme cluster boundaries (text/text_boundaries.h), and what each key does to them. No widget
// here: the text field (text_field.h) applies these and shows the result, and tests check them on their own.
#include <cstddef>
#include <string>
#include <string_view>

namespace glint {

struct TextEditState {
    std::string text;        // UTF-8
    std::size_t caret = 0;   // where typing goes; the selection's moving end
    std::size_t anchor = 0;  // the selection's fixed end; equal to caret when nothing is selected

    std::size_t selectionBegin() const { return caret < anchor ? caret : anchor; }
    std::size_t selectionEnd() const { return caret < anchor ? anchor : caret; }
    bool hasSelection() const { return caret != anchor; }
    std::string_view selected() const {
        return std::string_view(text).substr(selectionBegin(), selectionEnd() - selectionBegin());
    }
    bool operator==(const TextEditState&) const = default;
};

// Where a caret moves, in the text's logical (memory) order: a grapheme cluster back or on, to the start of the
// word before it or the end of the word after it (Control+arrows, as on Windows and GTK: a jump lands beside a
// word, never in the space between), or to the line's ends.
enum class CaretMove { ClusterBack, ClusterOn, WordBack, WordOn, LineStart, LineEnd };

// The caret moved; `extend` (Shift held) keeps the anchor, so the selection grows or shrinks; without it a move
// collapses a selection, ClusterBack and ClusterOn to its near and far end rather than moving past it.
TextEditState moveCaret(const TextEditState& state, CaretMove move, bool extend);
// Everything selected, the caret at the end.
TextEditState selectAll(const TextEditState& state);
// The word (or the run of spaces or punctuation) around the caret, selected: what a double-click does.
TextEditState selectWordAt(const TextEditState& state, std::size_t offset);
// `utf8` typed at the caret, replacing the selection. With `maxClusters` above 0, the text keeps at most that many
// grapheme clusters: what would pass it is cut from the end of what is inserted, whole clusters at a time.
// Line breaks and other control characters are dropped (a single line).
TextEditState insertText(const TextEditState& state, std::string_view utf8, std::size_t maxClusters);
// Backspace (`forward` false) or Delete: the selection, or one grapheme cluster before or after the caret, or with
// `word` the text to the start of the word before or the end of the word after (Control+Backspace).
TextEditState eraseText(const TextEditState& state, bool forward, bool word);

// What a text field keeps beside its text (Widget::text): the caret and anchor, how far its text is scrolled
// left to keep the caret in view, and when the caret last moved, which its blink counts from.
struct TextFieldState {
    std::size_t caret = 0;
    std::size_t anchor = 0;
    float scrollX = 0.0f;          // UI pixels
    double caretMovedAt = 0.0;     // InputState::clock
    double lastPressAt = -1.0;     // the last pointer press, for telling a double-click
    bool operator==(const TextFieldState&) const = default;
};

// The caret placed at `offset` (snapped to the nearest cluster boundary at or before it); `extend` keeps the anchor.
TextEditState placeCaret(const TextEditState& state, std::size_t offset, bool extend);
// The number of grapheme clusters in `utf8`.
std::size_t clusterCount(std::string_view utf8);

}  // namespace glint
