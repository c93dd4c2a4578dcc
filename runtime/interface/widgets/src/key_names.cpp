// The names of keys and key chords (include/glint/Input.h): one table, which the parser, the messages and the
// names written back all read.
#include <glint/Input.h>

#include "widgets/property_values.h"

#include <array>
#include <vector>

namespace glint {
namespace {

// In Key's order.
constexpr std::array<std::string_view, 40> kKeyNames = {
    "Tab", "Enter", "Space", "Escape", "Backspace", "Delete", "Left", "Right", "Up", "Down", "Home", "End",
    "PageUp", "PageDown", "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O", "P", "Q", "R",
    "S", "T", "U", "V", "W", "X", "Y", "Z"};

struct ModifierName {
    std::string_view name;
    KeyModifiers modifier;
};
// The first of each modifier's names is the one keyEventName writes.
constexpr std::array<ModifierName, 5> kModifierNames = {{{"Shift", KeyModifiers::Shift},
                                                        {"Control", KeyModifiers::Control},
                                                        {"Ctrl", KeyModifiers::Control},
                                                        {"Alt", KeyModifiers::Alt},
                                                        {"Super", KeyModifiers::Super}}};

std::vector<std::string_view> everyName() {
    std::vector<std::string_view> names(kKeyNames.begin(), kKeyNames.end());
    for (const ModifierName& modifier : kModifierNames) names.push_back(modifier.name);
    return names;
}

}  // namespace

std::string_view keyName(Key key) { return kKeyNames[static_cast<std::size_t>(key)]; }

std::string keyEventName(const KeyEvent& event) {
    std::string name;
    KeyModifiers written = KeyModifiers::None;
    for (const ModifierName& modifier : kModifierNames) {
        if (!holds(event.modifiers, modifier.modifier) || holds(written, modifier.modifier)) continue;
        name += std::string(modifier.name) + "+";
        written = written | modifier.modifier;
    }
    return name + std::string(keyName(event.key));
}

Result<KeyEvent> parseKeyEvent(std::string_view text) {
    KeyEvent event;
    std::optional<Key> key;
    std::size_t at = 0;
    while (true) {
        const std::size_t plus = text.find('+', at);
        const std::string_view part = text.substr(at, plus == std::string_view::npos ? std::string_view::npos : plus - at);
        const bool last = plus == std::string_view::npos;
        if (part.empty()) return Error{"'" + std::string(text) + "' has an empty part; write keys as Shift+Left"};
        bool known = false;
        for (std::size_t i = 0; i < kKeyNames.size() && !known; ++i) {
            if (kKeyNames[i] != part) continue;
            if (!last) return Error{"'" + std::string(text) + "' has the key '" + std::string(part) +
                                    "' before its end; the modifiers come first, as in Shift+Left"};
            key = static_cast<Key>(i);
            known = true;
        }
        for (const ModifierName& modifier : kModifierNames) {
            if (known || modifier.name != part) continue;
            if (holds(event.modifiers, modifier.modifier)) {
                return Error{"'" + std::string(text) + "' names the modifier " + std::string(part) + " twice"};
            }
            event.modifiers = event.modifiers | modifier.modifier;
            known = true;
        }
        if (!known) {
            const std::vector<std::string_view> names = everyName();
            return Error{"'" + std::string(part) + "' is not a key (Left, Home, Backspace, Enter, A to Z, ...) or a " +
                         "modifier (Shift, Control, Alt, Super)" + didYouMean(part, names)};
        }
        if (last) break;
        at = plus + 1;
    }
    if (!key) return Error{"'" + std::string(text) + "' names modifiers and no key; write it as Shift+Left"};
    event.key = *key;
    return event;
}

}  // namespace glint
