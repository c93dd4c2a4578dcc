#include "widgets/widget_states.h"

#include <algorithm>
#include <array>

namespace glint {
namespace {

constexpr std::array<std::string_view, 6> kStateNames = {"hovered", "focused", "pressed", "checked", "selected",
                                                         "disabled"};

unsigned bit(InteractionState state) { return 1u << static_cast<unsigned>(state); }

PropertyValue* findBase(WidgetBehaviour& behaviour, const PropertyDescriptor& property) {
    for (auto& [p, value] : behaviour.base) {
        if (p == &property) return &value;
    }
    return nullptr;
}

// The value a property should show: its base with the overrides of the active states on top, in priority order.
PropertyValue target(const WidgetBehaviour& behaviour, const PropertyDescriptor& property, PropertyValue base) {
    for (std::size_t s = 0; s < kStateNames.size(); ++s) {
        const auto state = static_cast<InteractionState>(s);
        if ((behaviour.activeStates & bit(state)) == 0) continue;
        for (const StateOverrides& overrides : behaviour.states) {
            if (overrides.state != state) continue;
            for (const PropertyOverride& o : overrides.overrides) {
                if (o.property == &property) base = o.value;
            }
        }
    }
    return base;
}

void show(StateContext context, Widget& widget, WidgetBehaviour& behaviour, const PropertyDescriptor& property,
          const PropertyValue& value, bool animate) {
    std::erase_if(behaviour.runningTransitions, [&](const RunningTransition& a) { return a.property == &property; });
    const Transition* transition = behaviour.transitionFor(property);
    const PropertyValue shown = property.get(widget);
    if (!animate || !transition || shown == value ||
        (transition->durationSeconds <= 0.0 && transition->delaySeconds <= 0.0)) {
        writeProperty(context.materials, widget, property, value);
        return;
    }
    // Start from what is on screen, so that a state flipping back mid-transition turns around smoothly.
    behaviour.runningTransitions.push_back({&property, shown, value, 0.0, *transition});
}

void refresh(StateContext context, Widget& widget, WidgetBehaviour& behaviour, bool animate) {
    for (const auto& [property, base] : behaviour.base) {
        show(context, widget, behaviour, *property, target(behaviour, *property, base), animate);
    }
}

}  // namespace

std::optional<InteractionState> interactionStateFromName(std::string_view name) {
    for (std::size_t i = 0; i < kStateNames.size(); ++i) {
        if (kStateNames[i] == name) return static_cast<InteractionState>(i);
    }
    return std::nullopt;
}

std::string_view interactionStateName(InteractionState state) { return kStateNames[static_cast<std::size_t>(state)]; }

std::span<const std::string_view> interactionStateNames() { return kStateNames; }

const Transition* WidgetBehaviour::transitionFor(const PropertyDescriptor& property) const {
    for (const Transition& transition : transitions) {
        if (transition.property == &property) return &transition;
    }
    return nullptr;
}

bool setInteractionState(StateContext context, Widget& widget, std::string_view state, bool on) {
    const std::optional<InteractionState> parsed = interactionStateFromName(state);
    if (!parsed) return false;
    setInteractionState(context, widget, *parsed, on);
    return true;
}

void setInteractionState(StateContext context, Widget& widget, InteractionState state, bool on) {
    WidgetBehaviour& behaviour = context.behaviours[widget.key];
    const unsigned active = on ? behaviour.activeStates | bit(state) : behaviour.activeStates & ~bit(state);
    if (active == behaviour.activeStates) return;
    behaviour.activeStates = active;
    refresh(context, widget, behaviour, true);
    // After the overrides, so that a state's animation runs over the value the state gives.
    for (Animation& animation : behaviour.animations) {
        if (animation.whileState == state) setAnimationRunning(animation, widget, on);
    }
}

bool isInteractionStateOn(StateContext context, const Widget& widget, InteractionState state) {
    const auto found = context.behaviours.find(widget.key);
    return found != context.behaviours.end() && (found->second.activeStates & bit(state)) != 0;
}

void setBaseProperty(StateContext context, Widget& widget, const PropertyDescriptor& property,
                     const PropertyValue& value, bool animate) {
    const auto found = context.behaviours.find(widget.key);
    PropertyValue* base = found != context.behaviours.end() ? findBase(found->second, property) : nullptr;
    if (base) {
        *base = value;
        show(context, widget, found->second, property, target(found->second, property, value), animate);
    } else {
        writeProperty(context.materials, widget, property, value);
    }
    if (property.name == "enabled") setInteractionState(context, widget, InteractionState::Disabled, !widget.enabled);
    if (property.name == "checked") setInteractionState(context, widget, InteractionState::Checked, widget.checked);
}

void writeProperty(const UiMaterials& materials, Widget& widget, const PropertyDescriptor& property,
                   const PropertyValue& value) {
    if (property.name == "material") {
        const std::optional<Material> material = materials.find(std::get<std::string>(value));
        if (!material) return;
        property.set(widget, value);
        widget.material = *material;
        return;
    }
    property.set(widget, value);
}

void settleBehaviour(StateContext context, Widget& widget) {
    const auto found = context.behaviours.find(widget.key);
    if (found != context.behaviours.end()) {
        WidgetBehaviour& behaviour = found->second;
        auto remember = [&](const PropertyDescriptor* property) {
            if (!findBase(behaviour, *property)) behaviour.base.emplace_back(property, property->get(widget));
        };
        for (const StateOverrides& state : behaviour.states) {
            for (const PropertyOverride& o : state.overrides) remember(o.property);
        }
        for (const Transition& transition : behaviour.transitions) remember(transition.property);
    }
    if (!widget.enabled) setInteractionState(context, widget, InteractionState::Disabled, true);
    if (widget.checked) setInteractionState(context, widget, InteractionState::Checked, true);
    // The first values appear at once: a UI does not fade in from its base values when it loads.
    const auto settled = context.behaviours.find(widget.key);
    if (settled != context.behaviours.end()) {
        refresh(context, widget, settled->second, false);
        settled->second.runningTransitions.clear();
        for (Animation& animation : settled->second.animations) advanceAnimation(animation, widget, 0.0);
    }
}

}  // namespace glint
