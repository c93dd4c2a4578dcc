#include "input.h"

#include "bindings.h"
#include "custom_widget_type.h"
#include "events.h"
#include "ui_tree.h"
#include "widget_states.h"

#include <algorithm>
#include <vector>

namespace glint {
namespace {

bool isControl(const Widget& w) {
    if (w.customType) return w.customType->interactive;
    return w.kind == WidgetKind::Button || w.kind == WidgetKind::Toggle || w.kind == WidgetKind::Slider;
}

void collectControls(Widget& widget, std::vector<Widget*>& out) {
    if (!widget.visible || !widget.enabled) return;
    if (isControl(widget)) out.push_back(&widget);
    for (auto& child : widget.children) collectControls(*child, out);
}

Widget* hitTestIn(Widget& widget, float x, float y) {
    if (!widget.visible || !widget.enabled) return nullptr;
    // Children draw over their parent, and later siblings over earlier ones: test them in reverse.
    for (auto it = widget.children.rbegin(); it != widget.children.rend(); ++it) {
        if (Widget* hit = hitTestIn(**it, x, y)) return hit;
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

bool setHovered(UiTree& tree, Widget* widget) {
    InputState& input = tree.input;
    if (input.hovered == widget) return false;
    if (input.hovered) setInteractionState(tree, *input.hovered, InteractionState::Hovered, false);
    input.hovered = widget;
    if (widget) setInteractionState(tree, *widget, InteractionState::Hovered, true);
    return true;
}

bool setFocused(UiTree& tree, Widget* widget) {
    InputState& input = tree.input;
    if (input.focused == widget) return false;
    if (input.focused) setInteractionState(tree, *input.focused, InteractionState::Focused, false);
    input.focused = widget;
    if (widget) setInteractionState(tree, *widget, InteractionState::Focused, true);
    return true;
}

// What a click (or Activate on the focused widget) does: a toggle flips, a button or an interactive custom
// widget fires on-click.
bool activate(UiTree& tree, Widget& widget) {
    if (widget.kind == WidgetKind::Toggle) return applyUserInput(tree, widget, "checked", !widget.checked);
    if (widget.kind == WidgetKind::Button || widget.kind == WidgetKind::Custom) return dispatch(tree, widget, "click");
    return false;
}

}  // namespace

Widget* hitTest(Widget& root, float x, float y) { return hitTestIn(root, x, y); }

bool handlePointer(UiTree& tree, const PointerEvent& event) {
    InputState& input = tree.input;
    switch (event.type) {
        case PointerEvent::Type::Move: {
            bool changed = setHovered(tree, hitTest(tree.root, event.x, event.y));
            if (input.dragging && input.pressed) {
                changed = applyUserInput(tree, *input.pressed, "value", sliderValueAt(*input.pressed, event.x)) || changed;
            }
            return changed;
        }
        case PointerEvent::Type::Press: {
            Widget* target = hitTest(tree.root, event.x, event.y);
            setHovered(tree, target);
            setFocused(tree, target);
            if (!target) return false;
            input.pressed = target;
            setInteractionState(tree, *target, InteractionState::Pressed, true);
            if (target->kind == WidgetKind::Slider) {
                input.dragging = true;
                applyUserInput(tree, *target, "value", sliderValueAt(*target, event.x));
            }
            return true;
        }
        case PointerEvent::Type::Release: {
            Widget* pressed = input.pressed;
            input.pressed = nullptr;
            input.dragging = false;
            if (!pressed) return false;
            setInteractionState(tree, *pressed, InteractionState::Pressed, false);
            // A click is a press and a release on the same widget; releasing elsewhere cancels it.
            if (hitTest(tree.root, event.x, event.y) == pressed) activate(tree, *pressed);
            return true;
        }
        case PointerEvent::Type::Leave: {
            const bool changed = setHovered(tree, nullptr);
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
            if (controls.empty()) return setFocused(tree, nullptr);
            const auto current = std::find(controls.begin(), controls.end(), input.focused);
            const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(controls.size());
            std::ptrdiff_t index = current == controls.end() ? (key == NavigationKey::Tab ? -1 : count)
                                                             : current - controls.begin();
            index = key == NavigationKey::Tab ? (index + 1) % count : (index - 1 + count) % count;
            return setFocused(tree, controls[static_cast<std::size_t>(index)]);
        }
        case NavigationKey::Activate:
            return input.focused && activate(tree, *input.focused);
        case NavigationKey::Increase:
        case NavigationKey::Decrease: {
            if (!input.focused || input.focused->kind != WidgetKind::Slider) return false;
            Widget& slider = *input.focused;
            const float step = 0.05f * (slider.maximum - slider.minimum) * (key == NavigationKey::Increase ? 1.0f : -1.0f);
            return applyUserInput(tree, slider, "value", std::clamp(slider.value + step, slider.minimum, slider.maximum));
        }
    }
    return false;
}

}  // namespace glint
