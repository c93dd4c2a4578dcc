#include "widgets/transitions.h"

#include "widgets/widget_states.h"

#include <algorithm>

namespace glint {

bool isAnimatable(PropertyType type) {
    return type == PropertyType::Number || type == PropertyType::Angle || type == PropertyType::Color ||
           type == PropertyType::Length;
}

PropertyValue interpolate(const PropertyValue& from, const PropertyValue& to, float progress) {
    if (from.index() != to.index()) return progress >= 1.0f ? to : from;
    if (const float* a = std::get_if<float>(&from)) {
        const float b = std::get<float>(to);
        return a[0] + (b - a[0]) * progress;
    }
    if (const glm::vec4* a = std::get_if<glm::vec4>(&from)) {
        return *a + (std::get<glm::vec4>(to) - *a) * progress;
    }
    if (const Length* a = std::get_if<Length>(&from)) {
        const Length& b = std::get<Length>(to);
        if (a->unit == b.unit && a->unit != Length::Unit::Auto && a->unit != Length::Unit::Fill) {
            return Length{a->unit, a->value + (b.value - a->value) * progress};
        }
    }
    return progress >= 1.0f ? to : from;
}

PropertyValue withinRange(const PropertyDescriptor& property, PropertyValue value) {
    if (float* number = std::get_if<float>(&value); number && property.type == PropertyType::Number) {
        *number = std::clamp(*number, property.minimum, property.maximum);
    }
    if (Length* length = std::get_if<Length>(&value)) length->value = std::max(length->value, 0.0f);
    return value;
}

void advanceTime(AnimationContext context, double seconds) {
    for (auto& [key, behaviour] : context.behaviours) {
        Widget* widget = context.widgets.find(key);
        if (!widget) {  // not a widget of this tree: nothing to animate
            behaviour.runningTransitions.clear();
            behaviour.animations.clear();
            continue;
        }
        for (RunningTransition& animation : behaviour.runningTransitions) {
            animation.elapsedSeconds += seconds;
            const double running = animation.elapsedSeconds - animation.transition.delaySeconds;
            if (running < 0.0) continue;
            const double duration = animation.transition.durationSeconds;
            const float fraction = duration > 0.0 ? static_cast<float>(std::min(running / duration, 1.0)) : 1.0f;
            const float eased = fraction >= 1.0f ? 1.0f : easedProgress(animation.transition.easing, fraction);
            const PropertyDescriptor& property = *animation.property;
            property.set(*widget, withinRange(property, fraction >= 1.0f ? animation.to
                                                                           : interpolate(animation.from, animation.to, eased)));
        }
        std::erase_if(behaviour.runningTransitions, [](const RunningTransition& a) {
            return a.elapsedSeconds - a.transition.delaySeconds >= a.transition.durationSeconds;
        });
        // After the transitions, so that an animation shows over the value a transition reaches.
        for (Animation& animation : behaviour.animations) advanceAnimation(animation, *widget, seconds);
    }
}

bool isAnimating(AnimationContext context) {
    return std::any_of(context.behaviours.begin(), context.behaviours.end(), [](const auto& entry) {
        const WidgetBehaviour& behaviour = entry.second;
        return !behaviour.runningTransitions.empty() ||
               std::any_of(behaviour.animations.begin(), behaviour.animations.end(), isInEffect);
    });
}

}  // namespace glint
