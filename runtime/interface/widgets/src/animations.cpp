#include "widgets/animations.h"

#include "widgets/transitions.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

// Gives the property its own value back, unless something else wrote it since the animation did.
void release(Animation& animation, Widget& widget) {
    if (animation.written && animation.own && animation.property->get(widget) == *animation.written) {
        animation.property->set(widget, *animation.own);
    }
    animation.written.reset();
}

}  // namespace

std::optional<PropertyValue> animatedValue(const Animation& animation, double seconds, const PropertyValue& own) {
    const double active = seconds - animation.delaySeconds;
    if (active < 0.0 || animation.durationSeconds <= 0.0 || animation.keyframes.size() < 2) return std::nullopt;
    const double iterations = active / animation.durationSeconds;
    if (animation.iterations && iterations >= *animation.iterations) return std::nullopt;
    const double iteration = std::floor(iterations);
    double fraction = iterations - iteration;
    if (animation.alternate && std::fmod(iteration, 2.0) == 1.0) fraction = 1.0 - fraction;
    // The interval of keyframes that holds the fraction: the last whose start is at or before it.
    const std::vector<Keyframe>& keyframes = animation.keyframes;
    std::size_t i = 0;
    while (i + 2 < keyframes.size() && keyframes[i + 1].at <= fraction) ++i;
    const Keyframe& start = keyframes[i];
    const Keyframe& end = keyframes[i + 1];
    const double span = end.at - start.at;
    const float local = span > 0.0 ? static_cast<float>(std::clamp((fraction - start.at) / span, 0.0, 1.0)) : 1.0f;
    const PropertyValue& from = start.value ? *start.value : own;
    const PropertyValue& to = end.value ? *end.value : own;
    return withinRange(*animation.property, interpolate(from, to, easedProgress(animation.easing, local)));
}

bool isInEffect(const Animation& animation) {
    if (!animation.running) return false;
    if (!animation.iterations) return true;
    return animation.elapsedSeconds < animation.delaySeconds + animation.durationSeconds * *animation.iterations;
}

void advanceAnimation(Animation& animation, Widget& widget, double seconds) {
    if (!animation.running) return;
    animation.elapsedSeconds += seconds;
    // A value other than the one last written came from the markup, a binding, a state or a transition: it is
    // the property's own now.
    const PropertyValue shown = animation.property->get(widget);
    if (!animation.written || shown != *animation.written) animation.own = shown;
    const std::optional<PropertyValue> value = animatedValue(animation, animation.elapsedSeconds, *animation.own);
    if (!value) {
        release(animation, widget);
        return;
    }
    animation.property->set(widget, *value);
    animation.written = *value;
}

void setAnimationRunning(Animation& animation, Widget& widget, bool running) {
    if (running == animation.running) return;
    animation.running = running;
    animation.elapsedSeconds = 0.0;
    if (running) {
        advanceAnimation(animation, widget, 0.0);
    } else {
        release(animation, widget);
    }
}

}  // namespace glint
