#include "widgets/text_field.h"

#include "text/text_boundaries.h"
#include "widgets/bindings.h"
#include "widgets/events.h"
#include "widgets/ui_tree.h"

#include <glint/Color.h>

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

constexpr std::string_view kBullet = "\u2022";  // what a password shows for each grapheme cluster
constexpr float kCaretWidth = 2.0f;
constexpr glm::vec3 kSelectionLinear{0.18f, 0.38f, 0.92f};
constexpr float kSelectionOpacity = 0.42f;
constexpr float kPlaceholderAlpha = 0.45f;

// The line a field shows and where a caret stands at each of its grapheme cluster boundaries.
struct FieldLine {
    std::vector<std::size_t> boundaries;  // in the field's text
    std::vector<float> carets;            // x of each boundary from the line's start, UI pixels
    std::string shown;                    // the text, or a bullet per cluster for a password
    float width = 0.0f;                   // of what is shown
    float height = 0.0f;                  // of a line at the field's font size
    Rect inner;                           // the field's frame inside its padding, left and right
    float start = 0.0f;                   // where the line starts from inner.x, before the scroll
};

FieldLine lineOf(const TextMeasurer& measurer, const Widget& field) {
    FieldLine line;
    line.boundaries = graphemeBoundaries(field.text);
    if (field.password) {
        std::vector<std::size_t> shownBoundaries;
        for (std::size_t i = 0; i < line.boundaries.size(); ++i) shownBoundaries.push_back(i * kBullet.size());
        for (std::size_t i = 1; i < line.boundaries.size(); ++i) line.shown += kBullet;
        line.carets = measurer.caretOffsets(line.shown, paragraphStyle(field), shownBoundaries);
    } else {
        line.shown = field.text;
        line.carets = measurer.caretOffsets(line.shown, paragraphStyle(field), line.boundaries);
    }
    const MeasuredSize measured = measurer.measure(line.shown, paragraphStyle(field));
    line.width = line.shown.empty() ? 0.0f : measured.width;
    line.height = measurer.measure("", paragraphStyle(field)).height;
    const float padding = std::min(field.padding, 0.5f * field.frame.width);
    line.inner = {field.frame.x + padding, field.frame.y, field.frame.width - 2.0f * padding, field.frame.height};
    // A line that fits (with the caret after it) sits where text-align says; a longer one starts at the left and
    // scrolls, as browsers' inputs do.
    const Alignment alignment = alongDirection(field.textAlignment, isRightToLeftParagraph(line.shown));
    const float free = std::max(line.inner.width - line.width - kCaretWidth, 0.0f);
    line.start = alignment == Alignment::Center ? 0.5f * free : alignment == Alignment::End ? free : 0.0f;
    return line;
}

// The x of the line's start on screen, scrolled.
float lineLeft(const FieldLine& line, const Widget& field) { return line.inner.x + line.start - field.textField.scrollX; }

float caretX(const FieldLine& line, std::size_t offset) {
    const auto found = std::lower_bound(line.boundaries.begin(), line.boundaries.end(), offset);
    const std::size_t index = std::min<std::size_t>(found - line.boundaries.begin(), line.carets.size() - 1);
    return line.carets[index];
}

// The boundary whose caret is nearest `x` (from the line's start).
std::size_t boundaryNearest(const FieldLine& line, float x) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < line.carets.size(); ++i) {
        if (std::abs(line.carets[i] - x) < std::abs(line.carets[best] - x)) best = i;
    }
    return line.boundaries[best];
}

// Scrolls the line so that the caret (and its width) lies inside the field, and no farther than the text needs.
void keepCaretInView(const UiTree& tree, Widget& field) {
    const FieldLine line = lineOf(*tree.text, field);
    TextFieldState& state = field.textField;
    const float x = caretX(line, state.caret);
    const float visible = std::max(line.inner.width - kCaretWidth, 0.0f);
    if (x - state.scrollX > visible) state.scrollX = x - visible;
    if (x - state.scrollX < 0.0f) state.scrollX = x;
    state.scrollX = std::clamp(state.scrollX, 0.0f, std::max(line.width + kCaretWidth - line.inner.width, 0.0f));
}

TextEditState editStateOf(const Widget& field) { return {field.text, field.textField.caret, field.textField.anchor}; }

// Applies an edit: the text through applyUserInput (which writes it back to a two-way binding and calls on-change),
// the caret and selection, the scroll that keeps the caret in view. True when anything changed.
bool commit(UiTree& tree, Widget& field, const TextEditState& edited) {
    const TextEditState before = editStateOf(field);
    if (edited == before) return false;
    if (edited.text != field.text) applyUserInput(tree, field, "text", edited.text);
    // An on-change handler may have set the text itself: then the caret stays where setting it left it.
    if (field.text == edited.text) {
        field.textField.caret = edited.caret;
        field.textField.anchor = edited.anchor;
    }
    field.textField.caretMovedAt = tree.input.clock;
    keepCaretInView(tree, field);
    return true;
}

std::size_t maxClustersOf(const Widget& field) { return static_cast<std::size_t>(std::max(field.maxLength, 0.0f)); }

// Left and Right move the caret across the screen: back and on in a left-to-right line, the other way in a
// right-to-left one (its first strong character is Hebrew or Arabic). Within a run of the other direction the caret
// moves in memory order, as Windows does; docs/widgets.md says why.
CaretMove arrowMove(const Widget& field, Key key, bool word) {
    const bool back = (key == Key::Left) != isRightToLeftParagraph(field.text);
    if (word) return back ? CaretMove::WordBack : CaretMove::WordOn;
    return back ? CaretMove::ClusterBack : CaretMove::ClusterOn;
}

}  // namespace

bool isTextField(const Widget& widget) { return widget.kind == WidgetKind::TextField; }

bool takesTyping(const Widget& widget) { return isTextField(widget) && widget.enabled && !widget.readOnly; }

bool textFieldKey(UiTree& tree, Widget& field, const KeyEvent& key) {
    const bool shift = holds(key.modifiers, KeyModifiers::Shift);
    const bool control = holds(key.modifiers, KeyModifiers::Control);
    const TextEditState state = editStateOf(field);
    const bool editable = takesTyping(field);
    switch (key.key) {
        case Key::Left:
        case Key::Right: return commit(tree, field, moveCaret(state, arrowMove(field, key.key, control), shift));
        case Key::Home: return commit(tree, field, moveCaret(state, CaretMove::LineStart, shift));
        case Key::End: return commit(tree, field, moveCaret(state, CaretMove::LineEnd, shift));
        case Key::Backspace:
        case Key::Delete: return editable && commit(tree, field, eraseText(state, key.key == Key::Delete, control));
        case Key::Enter: return dispatch(tree, field, "submit");
        case Key::A: return control && commit(tree, field, selectAll(state));
        case Key::C:
        case Key::X: {
            // A password gives nothing to the clipboard: what it masks should not leave it by another way.
            if (!control || !state.hasSelection() || field.password) return false;
            tree.clipboard->setText(state.selected());
            if (key.key == Key::C) return true;  // it changed the clipboard, if nothing on screen
            return editable && commit(tree, field, insertText(state, "", 0));
        }
        case Key::V:
            return control && editable && commit(tree, field, insertText(state, tree.clipboard->text(), maxClustersOf(field)));
        default: return false;
    }
}

bool textFieldText(UiTree& tree, Widget& field, std::string_view utf8) {
    if (!takesTyping(field)) return false;
    return commit(tree, field, insertText(editStateOf(field), utf8, maxClustersOf(field)));
}

bool pressTextField(UiTree& tree, Widget& field, float x) {
    const FieldLine line = lineOf(*tree.text, field);
    const std::size_t at = boundaryNearest(line, x - lineLeft(line, field));
    const bool second = field.textField.lastPressAt >= 0.0 && tree.input.clock - field.textField.lastPressAt <= kDoubleClickSeconds;
    // A third press starts again rather than selecting a word once more.
    field.textField.lastPressAt = second ? -1.0 : tree.input.clock;
    const TextEditState state = editStateOf(field);
    commit(tree, field, second ? selectWordAt(state, at) : placeCaret(state, at, false));
    field.textField.caretMovedAt = tree.input.clock;
    return true;  // a press changes the frame even where the caret already was: it restarts the blink
}

bool dragTextField(UiTree& tree, Widget& field, float x) {
    const FieldLine line = lineOf(*tree.text, field);
    const std::size_t at = boundaryNearest(line, x - lineLeft(line, field));
    return commit(tree, field, placeCaret(editStateOf(field), at, true));
}

void focusTextField(UiTree& tree, Widget& field) {
    field.textField.caret = field.textField.anchor = field.text.size();
    field.textField.caretMovedAt = tree.input.clock;
    keepCaretInView(tree, field);
}

bool caretShown(const UiTree& tree, const Widget& field) {
    const double since = tree.input.clock - field.textField.caretMovedAt;
    if (since >= kCaretBlinkSeconds || since < 0.0) return true;
    return std::fmod(since, 2.0 * kCaretBlinkHalfPeriodSeconds) < kCaretBlinkHalfPeriodSeconds;
}

void addTextField(const UiTree& tree, const Widget& field, float opacity, std::vector<DrawCommand>& out) {
    const Material face = field.surfaceMaterial();
    const glm::vec3 emission = srgbToLinear(glm::vec3(field.emission)) * field.emissionStrength * field.emission.a;
    const LitSurface backplate{field.frame, field.shape, face, opacity, emission};
    out.push_back(backplate);
    const FieldLine line = lineOf(*tree.text, field);
    // Whole pixels, as the renderer places a line (text_renderer.cpp), so the caret meets the glyphs' edges.
    const float lineX = std::round(lineLeft(line, field));
    const float lineY = field.frame.y + 0.5f * (field.frame.height - line.height);
    const Rect clip = line.inner;
    Shape flat;
    flat.cornerRadius = 0.0f;
    flat.bevel = BevelProfile::Flat;
    flat.bevelWidth = 0.0f;
    flat.curvature = 0.0f;
    const bool focused = tree.input.focused == &field;
    const TextFieldState& state = field.textField;
    if (focused && state.caret != state.anchor) {
        const float x0 = caretX(line, std::min(state.caret, state.anchor));
        const float x1 = caretX(line, std::max(state.caret, state.anchor));
        const Rect band{lineX + std::min(x0, x1), lineY, std::abs(x1 - x0), line.height};
        out.push_back(LitSurface{band, flat, tinted(*builtinMaterial("plastic"), kSelectionLinear / 0.45f),
                                 opacity * kSelectionOpacity, glm::vec3(0.0f), clip});
    }
    if (!line.shown.empty()) {
        // As wide as the line and more, so that the renderer never shortens it with an ellipsis: the clip cuts it.
        const Rect box{lineX, field.frame.y, std::max(line.width + field.fontSize, line.inner.width), field.frame.height};
        out.push_back(TextRun{box, line.shown, field.fontSize, field.textColor, Alignment::Start, opacity, {}, clip,
                              field.fontWeight, 1, 1.0f, field.legibilityGuard});
    } else if (!field.placeholder.empty()) {
        glm::vec4 dimmed = field.textColor;
        dimmed.a *= kPlaceholderAlpha;
        out.push_back(TextRun{line.inner, field.placeholder, field.fontSize, dimmed,
                              alongDirection(field.textAlignment, isRightToLeftParagraph(field.placeholder)), opacity, {}, clip,
                              field.fontWeight, 1, 1.0f, field.legibilityGuard});
    }
    if (focused && !field.readOnly && caretShown(tree, field)) {
        const Rect caret{lineX + caretX(line, state.caret) - 0.5f * kCaretWidth, lineY, kCaretWidth, line.height};
        const Rect caretClip{clip.x - kCaretWidth, clip.y, clip.width + 2.0f * kCaretWidth, clip.height};
        out.push_back(LitSurface{caret, flat, tinted(*builtinMaterial("plastic"), srgbToLinear(glm::vec3(field.textColor)) / 0.45f),
                                 opacity, glm::vec3(0.0f), caretClip});
    }
}

}  // namespace glint
