#include "widgets/input.h"

#include "widgets/bindings.h"
#include "widgets/custom_widget_type.h"
#include "widgets/events.h"
#include "widgets/list_view.h"
#include "widgets/properties.h"
#include "widgets/pages.h"
#include "widgets/scrolling.h"
#include "widgets/text_field.h"
#include "widgets/ui_tree.h"
#include "widgets/widget_states.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace glint {
namespace {

// A scroll view is one too: a press on its content focuses it, and with the focus it takes the scrolling keys.
bool isControl(const Widget& w) {
    if (w.customType) return w.customType->interactive;
    return w.kind == WidgetKind::Button || w.kind == WidgetKind::Toggle || w.kind == WidgetKind::Slider ||
           isTextField(w) || isScrollView(w);
}

void collectControls(Widget& widget, std::vector<Widget*>& out) {
    if (!widget.visible || !widget.enabled) return;
    if (isControl(widget)) out.push_back(&widget);
    for (auto& child : widget.children) {
        if (!isHiddenPage(widget, *child)) collectControls(*child, out);
    }
}

// The control under (x, y) in `widget`'s subtree, or null; `absorbed` is set when the pointer is taken there by
// no control, so that nothing drawn beneath gets it either.
Widget* hitTestIn(Widget& widget, float x, float y, bool& absorbed) {
    if (!widget.visible || !widget.enabled) return nullptr;
    if (isScrollView(widget) && !widget.frame.contains(x, y)) return nullptr;  // its content is clipped to it
    if (leavingPage(widget)) {
        // Pages changing page take no pointer (widgets/pages.h says why), and pass none to what lies beneath.
        absorbed = widget.frame.contains(x, y);
        return nullptr;
    }
    // Children draw over their parent, and later siblings over earlier ones: test them in reverse.
    for (auto it = widget.children.rbegin(); it != widget.children.rend(); ++it) {
        if (isHiddenPage(widget, **it)) continue;
        if (Widget* hit = hitTestIn(**it, x, y, absorbed)) return hit;
        if (absorbed) return nullptr;
    }
    return isControl(widget) && widget.frame.contains(x, y) ? &widget : nullptr;
}

// The slider value under the pointer: the knob's centre runs along the track inset by half a knob.
float sliderValueAt(const Widget& slider, float x) {
    const float thumb = slider.frame.height;
    const float track = std::max(slider.frame.width - thumb, 1.0f);
    const float fraction = std::clamp((x - slider.frame.x - 0.5f * thumb) / track, 0.0f, 1.0f);
    return slider.minimum + fraction * (slider.maximum - slider.minimum);
}

// Where a custom type's drag puts the pointer (x, y) on its range, as a fraction from minimum to maximum
// (DragAxis in WidgetType.h); none at the very centre of a knob, where no angle is defined.
std::optional<float> dragFractionAt(const Rect& frame, DragAxis axis, float x, float y) {
    switch (axis) {
        case DragAxis::Horizontal: return std::clamp((x - frame.x) / std::max(frame.width, 1.0f), 0.0f, 1.0f);
        case DragAxis::Vertical:
            return std::clamp((frame.y + frame.height - y) / std::max(frame.height, 1.0f), 0.0f, 1.0f);
        case DragAxis::Rotary: {
            const float dx = x - (frame.x + 0.5f * frame.width), up = frame.y + 0.5f * frame.height - y;
            if (dx * dx + up * up < 1.0f) return std::nullopt;
            constexpr float kSweep = 270.0f, kPi = 3.14159265f;
            const float clockwiseFromTop = std::atan2(dx, up) * 180.0f / kPi;  // -180..180, 0 straight up
            return std::clamp((clockwiseFromTop + 0.5f * kSweep) / kSweep, 0.0f, 1.0f);
        }
    }
    return std::nullopt;
}

// The property a widget's pointer drag and Increase/Decrease keys set: a slider's value, a custom type's dragged
// number; none for other widgets.
const PropertyDescriptor* draggedProperty(const Widget& widget) {
    if (widget.kind == WidgetKind::Slider) return findProperty(classOf(widget), "value");
    const WidgetType::Definition* type = widget.customType.get();
    if (type && type->dragSlot) return &type->properties[*type->dragSlot];
    return nullptr;
}

// Sets the dragged property to what the pointer at (x, y) says; false when nothing was set (a custom type's
// number that the pointer leaves where it was sets nothing, so a still pointer calls no on-change).
bool dragTo(UiTree& tree, Widget& widget, float x, float y) {
    if (isTextField(widget)) return dragTextField(tree, widget, x);
    if (widget.kind == WidgetKind::Slider) return applyUserInput(tree, widget, "value", sliderValueAt(widget, x));
    const PropertyDescriptor* property = draggedProperty(widget);
    if (!property) return false;
    const std::optional<float> fraction = dragFractionAt(widget.frame, widget.customType->dragAxis, x, y);
    if (!fraction) return false;
    const float value = property->minimum + *fraction * (property->maximum - property->minimum);
    if (std::get<float>(property->get(widget)) == value) return false;
    return applyUserInput(tree, widget, property->name, value);
}

// Increase/Decrease on the focused widget: a twentieth of its dragged property's range (a slider's own
// minimum and maximum, or the range a custom type declares); applyUserInput keeps the value within it.
bool stepDragged(UiTree& tree, Widget& widget, float direction) {
    const PropertyDescriptor* property = draggedProperty(widget);
    if (!property) return false;
    const bool slider = widget.kind == WidgetKind::Slider;
    const float range = slider ? widget.maximum - widget.minimum : property->maximum - property->minimum;
    const float value = std::get<float>(property->get(widget)) + 0.05f * range * direction;
    return applyUserInput(tree, widget, property->name, value);
}

bool setHovered(UiTree& tree, Widget* widget) {
    InputState& input = tree.input;
    if (input.hovered == widget) return false;
    if (input.hovered) setInteractionState(tree, *input.hovered, InteractionState::Hovered, false);
    input.hovered = widget;
    if (widget) setInteractionState(tree, *widget, InteractionState::Hovered, true);
    return true;
}

enum class FocusOrigin { Pointer, Keyboard };

// A text field shows its ring for a pointer's focus too, as browsers' :focus-visible does for text inputs: the
// keyboard is what it is focused for.
bool setFocused(UiTree& tree, Widget* widget, FocusOrigin origin) {
    InputState& input = tree.input;
    const bool visible = origin == FocusOrigin::Keyboard || (widget && isTextField(*widget));
    if (input.focused == widget && input.focusVisible == visible) return false;
    input.focusVisible = visible;
    if (input.focused == widget) return true;  // the same focus, its ring now shown or hidden
    if (input.focused) setInteractionState(tree, *input.focused, InteractionState::Focused, false);
    input.focused = widget;
    if (widget && isTextField(*widget) && origin == FocusOrigin::Keyboard) focusTextField(tree, *widget);
    if (widget) setInteractionState(tree, *widget, InteractionState::Focused, true);
    return true;
}

// A key that acts on the focused widget shows its ring, as Tab would have.
bool showFocus(UiTree& tree) {
    if (!tree.input.focused || tree.input.focusVisible) return false;
    tree.input.focusVisible = true;
    return true;
}

// What a click (or Activate on the focused widget) does: a toggle flips, a button or an interactive custom
// widget fires on-click.
bool activate(UiTree& tree, Widget& widget) {
    if (widget.kind == WidgetKind::Toggle) return applyUserInput(tree, widget, "checked", !widget.checked);
    if (widget.kind == WidgetKind::Button || widget.kind == WidgetKind::Custom) return dispatch(tree, widget, "click");
    return false;
}

// The navigation a key stands for when no text field takes it.
std::optional<NavigationKey> navigationOf(const KeyEvent& event) {
    const bool shift = holds(event.modifiers, KeyModifiers::Shift);
    if (event.modifiers != KeyModifiers::None && !(event.key == Key::Tab && event.modifiers == KeyModifiers::Shift)) {
        return std::nullopt;  // Control+Left and the like are a text field's, or the application's
    }
    switch (event.key) {
        case Key::Tab: return shift ? NavigationKey::ShiftTab : NavigationKey::Tab;
        case Key::Enter:
        case Key::Space: return NavigationKey::Activate;
        case Key::Left: return NavigationKey::Left;
        case Key::Right: return NavigationKey::Right;
        case Key::Up: return NavigationKey::Up;
        case Key::Down: return NavigationKey::Down;
        case Key::Home: return NavigationKey::Home;
        case Key::End: return NavigationKey::End;
        case Key::PageUp: return NavigationKey::PageUp;
        case Key::PageDown: return NavigationKey::PageDown;
        default: return std::nullopt;
    }
}

}  // namespace

Widget* hitTest(Widget& root, float x, float y) {
    bool absorbed = false;
    return hitTestIn(root, x, y, absorbed);
}

bool focusByKeyboard(UiTree& tree, Widget& widget) { return setFocused(tree, &widget, FocusOrigin::Keyboard); }

void focusInto(UiTree& tree, Widget& container) {
    std::vector<Widget*> controls;
    collectControls(container, controls);
    setFocused(tree, controls.empty() ? nullptr : controls.front(),
               tree.input.focusVisible ? FocusOrigin::Keyboard : FocusOrigin::Pointer);
}

bool isFocusable(UiTree& tree, const Widget& widget) {
    std::vector<Widget*> controls;
    collectControls(tree.root, controls);
    return std::find(controls.begin(), controls.end(), &widget) != controls.end();
}

bool handleKey(UiTree& tree, const KeyEvent& event) {
    // The focused text field has every key but Tab and Escape, whether or not it does anything with it: an arrow
    // at the end of the line neither scrolls what holds the field nor reaches the application.
    Widget* focused = tree.input.focused;
    if (focused && isTextField(*focused) && event.key != Key::Tab && event.key != Key::Escape) {
        const bool shown = showFocus(tree);
        return textFieldKey(tree, *focused, event) || shown;
    }
    const std::optional<NavigationKey> navigation = navigationOf(event);
    return navigation && handleKey(tree, *navigation);
}

bool handleText(UiTree& tree, std::string_view utf8) {
    Widget* focused = tree.input.focused;
    return focused && textFieldText(tree, *focused, utf8);
}

bool wantsText(const UiTree& tree) { return tree.input.focused && takesTyping(*tree.input.focused); }

bool handlePointer(UiTree& tree, const PointerEvent& event) {
    InputState& input = tree.input;
    switch (event.type) {
        case PointerEvent::Type::Move: {
            bool changed = setHovered(tree, hitTest(tree.root, event.x, event.y));
            if (input.dragging && input.pressed) changed = dragTo(tree, *input.pressed, event.x, event.y) || changed;
            return dragScrollContent(tree, event.x, event.y) || changed;
        }
        case PointerEvent::Type::Press: {
            Widget* target = hitTest(tree.root, event.x, event.y);
            setHovered(tree, target);
            setFocused(tree, target, FocusOrigin::Pointer);
            // A press that stops moving content is only that: the control under it is not pressed.
            if (pressScrollContent(tree, event.x, event.y, target)) return true;
            if (!target) return false;
            input.pressed = target;
            setInteractionState(tree, *target, InteractionState::Pressed, true);
            if (isTextField(*target)) {
                input.dragging = true;  // the selection follows the pointer
                pressTextField(tree, *target, event.x);
            } else if (draggedProperty(*target)) {
                input.dragging = true;
                dragTo(tree, *target, event.x, event.y);
            }
            return true;
        }
        case PointerEvent::Type::Release: {
            const bool letGo = releaseScrollContent(tree, event.x, event.y, true);
            Widget* pressed = input.pressed;
            input.pressed = nullptr;
            input.dragging = false;
            if (!pressed) return letGo;
            setInteractionState(tree, *pressed, InteractionState::Pressed, false);
            // A click is a press and a release on the same widget; releasing elsewhere cancels it.
            if (hitTest(tree.root, event.x, event.y) == pressed) {
                // A click on a list view's row, or on a control in it, selects the row.
                if (ListView* list = listViewHolding(tree, pressed)) {
                    if (const std::optional<std::size_t> row = list->rowAt(event.x, event.y)) list->select(*row);
                }
                activate(tree, *pressed);
            }
            return true;
        }
        case PointerEvent::Type::Leave: {
            const bool letGo = releaseScrollContent(tree, event.x, event.y, false);
            const bool changed = setHovered(tree, nullptr) || letGo;
            if (input.pressed) setInteractionState(tree, *input.pressed, InteractionState::Pressed, false);
            input.pressed = nullptr;
            input.dragging = false;
            return changed;
        }
    }
    return false;
}

bool handleKey(UiTree& tree, NavigationKey key) {
    InputState& input = tree.input;
    std::vector<Widget*> controls;
    collectControls(tree.root, controls);
    switch (key) {
        case NavigationKey::Tab:
        case NavigationKey::ShiftTab: {
            if (controls.empty()) return setFocused(tree, nullptr, FocusOrigin::Keyboard);
            const auto current = std::find(controls.begin(), controls.end(), input.focused);
            const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(controls.size());
            std::ptrdiff_t index = current == controls.end() ? (key == NavigationKey::Tab ? -1 : count)
                                                             : current - controls.begin();
            index = key == NavigationKey::Tab ? (index + 1) % count : (index - 1 + count) % count;
            Widget& next = *controls[static_cast<std::size_t>(index)];
            const bool moved = setFocused(tree, &next, FocusOrigin::Keyboard);
            return scrollIntoView(tree, next) || moved;
        }
        case NavigationKey::Activate: {
            const bool shown = showFocus(tree);
            return (input.focused && activate(tree, *input.focused)) || shown;
        }
        case NavigationKey::Increase:
        case NavigationKey::Decrease: {
            const bool shown = showFocus(tree);
            const float step = key == NavigationKey::Increase ? 1.0f : -1.0f;
            return (input.focused && stepDragged(tree, *input.focused, step)) || shown;
        }
        case NavigationKey::Up:
        case NavigationKey::Down:
        case NavigationKey::Left:
        case NavigationKey::Right: {
            const bool shown = showFocus(tree);
            const float step = key == NavigationKey::Up || key == NavigationKey::Right ? 1.0f : -1.0f;
            if (input.focused && draggedProperty(*input.focused)) return stepDragged(tree, *input.focused, step) || shown;
            if (ListView* list = listViewHolding(tree, input.focused); list && list->handleKey(key)) return true;
            return scrollByKey(tree, key) || shown;
        }
        case NavigationKey::PageUp:
        case NavigationKey::PageDown:
        case NavigationKey::Home:
        case NavigationKey::End: {
            const bool shown = showFocus(tree);
            if (ListView* list = listViewHolding(tree, input.focused); list && list->handleKey(key)) return true;
            return scrollByKey(tree, key) || shown;
        }
    }
    return false;
}

}  // namespace glint
