#pragma once
// Transitions: a property that changes (a state turns on, a binding delivers a new value) glides from what is
// shown to its new value over a duration with an easing curve, as CSS transitions do. advanceTime steps them.
#include "easing.h"
#include "properties.h"

namespace glint {

struct UiTree;

struct Transition {
    const PropertyDescriptor* property = nullptr;
    double durationSeconds = 0.0;
    double delaySeconds = 0.0;
    Easing easing;
};

struct Animation {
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

// Moves every running transition of the tree `seconds` forward and writes the values they reach.
void advanceTime(UiTree& tree, double seconds);

// Whether any transition of the tree is still running (a frame loop may sleep when none is).
bool isAnimating(const UiTree& tree);

}  // namespace glint
