#pragma once
// Transitions: a property that changes (a state turns on, a binding delivers a new value) glides from what is
// shown to its new value over a duration with an easing curve, as CSS transitions do. advanceTime steps them.
#include "widgets/easing.h"
#include "widgets/properties.h"
#include "widgets/widget_index.h"

#include <unordered_map>

namespace glint {

struct UiTree;
struct WidgetBehaviour;

struct Transition {
    const PropertyDescriptor* property = nullptr;
    double durationSeconds = 0.0;
    double delaySeconds = 0.0;
    Easing easing;
};

struct RunningTransition {
    const PropertyDescriptor* property = nullptr;
    PropertyValue from;
    PropertyValue to;
    double elapsedSeconds = 0.0;
    Transition transition;
};

// Numbers, angles, colours and lengths animate; booleans, names and enums have no values in between.
bool isAnimatable(PropertyType type);

// The value a fraction `progress` (already eased) of the way from `from` to `to`. Colours blend per sRGB
// channel as CSS does; lengths of different units, and values that do not animate, jump at the end.
PropertyValue interpolate(const PropertyValue& from, const PropertyValue& to, float progress);

// The value held within what the property takes (a number within its range, a length not below 0): an easing
// curve that overshoots (cubic-bezier with y outside [0, 1]) must not leave it.
PropertyValue withinRange(const PropertyDescriptor& property, PropertyValue value);

// What transitions reach: the widgets' behaviours (widget_states.h), which hold the running transitions, and the
// widgets they animate. A tree gives its own (ui_tree.cpp).
struct AnimationContext {
    std::unordered_map<WidgetKey, WidgetBehaviour>& behaviours;
    const WidgetIndex& widgets;

    AnimationContext(std::unordered_map<WidgetKey, WidgetBehaviour>& widgetBehaviours, const WidgetIndex& index)
        : behaviours(widgetBehaviours), widgets(index) {}
    AnimationContext(UiTree& tree);
};

// Moves every running transition and animation (animations.h) `seconds` forward and writes the values they reach.
void advanceTime(AnimationContext context, double seconds);

// Whether any transition or animation is still running (a frame loop may sleep when none is).
bool isAnimating(AnimationContext context);

}  // namespace glint
