#pragma once
// Interaction states (pressed, hovered, ...) and what they change. A widget's <state> children override
// properties while the state is on; the values beneath the overrides are kept as the widget's base, so that a
// state turning off, or a binding writing while a state is on, always lands on the right value.
#include "widgets/animations.h"
#include "widgets/material.h"
#include "widgets/properties.h"
#include "widgets/transitions.h"

#include <optional>
#include <span>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace glint {

struct UiTree;

// In priority order: when several states are on, a later one's override wins (disabled beats everything).
// Selected: the row a <list-view> has selected (list_view.h), on every widget of that row.
enum class InteractionState { Hovered, Focused, Pressed, Checked, Selected, Disabled };

std::optional<InteractionState> interactionStateFromName(std::string_view name);
std::string_view interactionStateName(InteractionState state);
std::span<const std::string_view> interactionStateNames();

struct PropertyOverride {
    const PropertyDescriptor* property = nullptr;
    PropertyValue value;
};

struct StateOverrides {
    InteractionState state = InteractionState::Pressed;
    std::vector<PropertyOverride> overrides;
};

// The behaviour markup gave one widget; widgets without states, transitions or animations have none until a state
// is set.
struct WidgetBehaviour {
    std::vector<StateOverrides> states;
    std::vector<Transition> transitions;
    unsigned activeStates = 0;  // bit per InteractionState
    // The value beneath the overrides of every property a state overrides or a transition animates.
    std::vector<std::pair<const PropertyDescriptor*, PropertyValue>> base;
    std::vector<RunningTransition> runningTransitions;
    std::vector<Animation> animations;  // its <animation>s, in source order: a later one shows over an earlier

    const Transition* transitionFor(const PropertyDescriptor& property) const;
};

// The behaviours of a tree's widgets, by the widget's key.
using WidgetBehaviours = std::unordered_map<WidgetKey, WidgetBehaviour>;

// What states reach: the widgets' behaviours, and the materials a state's `material` names. A tree gives its own
// (ui_tree.cpp).
struct StateContext {
    WidgetBehaviours& behaviours;
    const UiMaterials& materials;

    StateContext(WidgetBehaviours& widgetBehaviours, const UiMaterials& uiMaterials)
        : behaviours(widgetBehaviours), materials(uiMaterials) {}
    StateContext(UiTree& tree);
};

// Turns a state on or off and moves every property it overrides to its new value, through the property's
// transition when it has one, and starts or stops the animations declared in it. False for a name that is not a
// state.
bool setInteractionState(StateContext context, Widget& widget, std::string_view state, bool on);
void setInteractionState(StateContext context, Widget& widget, InteractionState state, bool on);
bool isInteractionStateOn(StateContext context, const Widget& widget, InteractionState state);

// Sets a property's value beneath any state override (what bindings and the application write). Writing
// `enabled` or `checked` also turns the disabled or checked state off or on. `animate` false skips the
// transition (the first values of a freshly loaded tree).
void setBaseProperty(StateContext context, Widget& widget, const PropertyDescriptor& property,
                     const PropertyValue& value, bool animate = true);

// Writes a value through the property table, resolving a material name against `materials`; an unknown material
// name is ignored, so the widget keeps the one it had.
void writeProperty(const UiMaterials& materials, Widget& widget, const PropertyDescriptor& property,
                   const PropertyValue& value);

// Records the current values of the properties that states override or transitions animate as the widget's
// base, turns on the states its properties imply (disabled, checked) and shows its running animations' first
// values. Called once when the tree is built.
void settleBehaviour(StateContext context, Widget& widget);

}  // namespace glint
