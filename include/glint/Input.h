#pragma once
// Input a Ui understands: pointer (mouse or touch) events in UI pixels and the keys of keyboard navigation.
namespace glint {

struct PointerEvent {
    enum class Type { Move, Press, Release, Leave };
    Type type = Type::Move;
    float x = 0.0f;  // UI pixels, y down, in the size the Ui was last laid out at
    float y = 0.0f;
};

// Keyboard navigation: Tab and ShiftTab move the focus, Activate (Enter or Space) clicks the focused widget,
// Increase and Decrease step a focused slider (arrow keys).
enum class NavigationKey { Tab, ShiftTab, Activate, Increase, Decrease };

}  // namespace glint
