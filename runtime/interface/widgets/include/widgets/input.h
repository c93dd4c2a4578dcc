#pragma once
// Pointer and keyboard input: hit testing, hover, press, click, focus and slider drags, turned into interaction
// states (widget_states.h), user edits (bindings.h) and events (events.h).
#include <glint/Input.h>

#include "widgets/widget.h"

namespace glint {

struct UiTree;

struct InputState {
    Widget* hovered = nullptr;
    Widget* pressed = nullptr;  // the widget the pointer went down on; a release over it clicks
    Widget* focused = nullptr;
    // The focus ring shows for focus the keyboard gave or used (Tab, Activate, Increase/Decrease), as CSS's
    // :focus-visible does, and not for the focus a pointer press gives; the Focused state applies either way.
    bool focusVisible = false;
    bool dragging = false;      // `pressed` follows the pointer: a slider, or a custom type with a drag
};

// The topmost visible, enabled control (button, toggle, slider, interactive custom widget) whose frame contains
// (x, y).
Widget* hitTest(Widget& root, float x, float y);

bool handlePointer(UiTree& tree, const PointerEvent& event);
bool handleKey(UiTree& tree, NavigationKey key);

}  // namespace glint
