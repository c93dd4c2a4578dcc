#pragma once
// Input a Ui understands: pointer (mouse or touch) events in framebuffer pixels, the wheel, named keys with their
// modifiers, the text a keyboard types (Ui::handleText), and the keys of keyboard navigation.
#include <glint/Export.h>
#include <glint/Result.h>

#include <string>
#include <string_view>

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

// A key by what it does, not by the character it types: text arrives apart from keys, as UTF-8 through
// Ui::handleText, so that an input method, a dead key or a layout's AltGr gives what the user meant. The letters are
// here for the shortcuts (Control+A, C, X, V), named as on a US layout.
enum class Key {
    Tab, Enter, Space, Escape, Backspace, Delete, Left, Right, Up, Down, Home, End, PageUp, PageDown,
    A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z
};

// Modifier keys held while a key went down, as a bit set: Shift | Control.
enum class KeyModifiers : unsigned { None = 0, Shift = 1, Control = 2, Alt = 4, Super = 8 };
constexpr KeyModifiers operator|(KeyModifiers a, KeyModifiers b) {
    return static_cast<KeyModifiers>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
constexpr bool holds(KeyModifiers held, KeyModifiers wanted) {
    return (static_cast<unsigned>(held) & static_cast<unsigned>(wanted)) == static_cast<unsigned>(wanted);
}

// A key going down (or repeating while held) with the modifiers held then. Ui::handleKey gives it to the focused
// text field, and otherwise reads it as navigation: Tab and Shift+Tab, Enter and Space (Activate), the arrows,
// Page Up and Down, Home and End.
struct KeyEvent {
    Key key = Key::Tab;
    KeyModifiers modifiers = KeyModifiers::None;
    bool operator==(const KeyEvent&) const = default;
};

// A key's name ("Left", "Backspace", "A") and a key event written as its modifiers and its name joined by '+'
// ("Shift+Left", "Control+A"; "Ctrl" is read as Control): what `glint snap --action key:ID=NAME` takes.
GLINT_API std::string_view keyName(Key key);
GLINT_API std::string keyEventName(const KeyEvent& event);
// The key event `text` names; the error names a part that is no key or modifier (with the nearest name), a
// modifier written twice, or a chord without exactly one key after its modifiers.
GLINT_API Result<KeyEvent> parseKeyEvent(std::string_view text);

}  // namespace glint
