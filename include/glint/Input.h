#pragma once
// Input a Ui understands: pointer (mouse or touch) events in framebuffer pixels, the wheel, and the keys of
// keyboard navigation.
namespace glint {

struct PointerEvent {
    enum class Type { Move, Press, Release, Leave };
    Type type = Type::Move;
    float x = 0.0f;  // framebuffer pixels, y down, in the frame the Ui was last laid out in (Ui::transform)
    float y = 0.0f;
};

// A mouse wheel or trackpad scroll with the pointer at (x, y): the content under it moves by (dx, dy) pixels, as
// far as its scroll view goes. dy > 0 moves the content down, showing what lies above, as a wheel turned away
// from the user does; dx > 0 moves it right. (The window backend turns a wheel's notch into
// kWheelPixelsPerStep, WindowBackend.h.)
struct WheelEvent {
    float x = 0.0f;  // framebuffer pixels, as PointerEvent's; so are dx and dy
    float y = 0.0f;
    float dx = 0.0f;
    float dy = 0.0f;
};

// Keyboard navigation: Tab and ShiftTab move the focus, Activate (Enter or Space) clicks the focused widget,
// Increase and Decrease step a focused slider. The arrows step a focused slider too (Right and Up increase), or
// scroll the scroll view that holds the focus by a line (a list view moves its selection); Page Up and Down
// scroll it by a page, Home and End to its ends.
enum class NavigationKey { Tab, ShiftTab, Activate, Increase, Decrease, Up, Down, Left, Right, PageUp, PageDown, Home, End };

}  // namespace glint
