#pragma once
// Pointer and keyboard input: hit testing, hover, press, click, focus and slider drags, turned into interaction
// states (widget_states.h), user edits (bindings.h) and events (events.h).
#include <glint/Input.h>

#include "widgets/widget.h"

#include <array>
#include <cstddef>

namespace glint {

struct UiTree;

struct PointerSample {
    double seconds = 0.0;  // InputState::clock when the pointer was there
    float x = 0.0f;
    float y = 0.0f;
};

// A press that may drag a scroll view's content (scrolling.h).
struct ScrollDrag {
    Widget* view = nullptr;    // none: the press is no scroll view's
    PointerSample pressedAt;
    float startX = 0.0f;       // the view's position at the press, as the drag that would have put it there
    float startY = 0.0f;
    bool dragging = false;     // the pointer has passed the slop and moves the content
    std::array<PointerSample, 16> samples{};  // the latest, oldest overwritten first
    std::size_t sampleCount = 0;
};

struct InputState {
    Widget* hovered = nullptr;
    Widget* pressed = nullptr;  // the widget the pointer went down on; a release over it clicks
    Widget* focused = nullptr;
    // The focus ring shows for focus the keyboard gave or used (Tab, Activate, Increase/Decrease), as CSS's
    // :focus-visible does, and not for the focus a pointer press gives; the Focused state applies either way.
    bool focusVisible = false;
    bool dragging = false;      // `pressed` follows the pointer: a slider, or a custom type with a drag
    ScrollDrag scrollDrag;
    double clock = 0.0;         // seconds of Ui::update so far, which times the pointer's samples
};

// The topmost visible, enabled control (button, toggle, slider, interactive custom widget) whose frame contains
// (x, y).
Widget* hitTest(Widget& root, float x, float y);

bool handlePointer(UiTree& tree, const PointerEvent& event);
bool handleKey(UiTree& tree, NavigationKey key);
// A named key: the focused text field's when it takes it, else the navigation key it stands for (Ui::handleKey).
bool handleKey(UiTree& tree, const KeyEvent& event);
// Text as typed, for the focused text field (Ui::handleText).
bool handleText(UiTree& tree, std::string_view utf8);
// Whether the focused widget takes text.
bool wantsText(const UiTree& tree);
// Gives `widget` the focus as the keyboard does (its ring shows); false when it had it already.
bool focusByKeyboard(UiTree& tree, Widget& widget);
// Moves the focus to the first widget Tab reaches inside `container` (a page just shown), its ring shown or not
// as the focus's was; with none there, nothing has the focus.
void focusInto(UiTree& tree, Widget& container);
// Whether Tab reaches `widget`: a visible, enabled control on a shown page.
bool isFocusable(UiTree& tree, const Widget& widget);

}  // namespace glint
