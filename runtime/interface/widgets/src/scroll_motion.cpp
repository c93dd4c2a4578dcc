#include "widgets/scroll_motion.h"

#include <cmath>

namespace glint {
namespace {

// The fastest a flick may reach an end: its spring, o(t) = v t exp(-w t), peaks at v / (w e).
float fastestArrival(const ScrollAxis& axis) { return axis.overscrollLimit() * kSpringRate * std::exp(1.0f); }

void stop(ScrollAxis& axis) {
    axis.velocity = 0.0f;
    axis.motion = AxisMotion::Still;
}

// Past an end the spring pulls the overscroll o back: o'' = -2 w o' - w^2 o. Over `seconds` from (o, v):
// o(t) = (o + (v + w o) t) exp(-w t), v(t) = (v - w (v + w o) t) exp(-w t).
void spring(ScrollAxis& axis, float seconds) {
    const float end = std::clamp(axis.position, 0.0f, axis.range);
    const float o = axis.position - end, v = axis.velocity;
    const float decay = std::exp(-kSpringRate * seconds), k = v + kSpringRate * o;
    const float after = (o + k * seconds) * decay;
    axis.velocity = (v - kSpringRate * k * seconds) * decay;
    axis.position = end + after;
    if (after * o < 0.0f && axis.overscroll() == 0.0f) {
        // Thrown back past the end into the content: it coasts on from there.
        axis.motion = std::abs(axis.velocity) < kFlingStopSpeed ? AxisMotion::Still : AxisMotion::Flung;
        if (axis.motion == AxisMotion::Still) axis.velocity = 0.0f;
        return;
    }
    if (std::abs(after) < kSpringStopDistance && std::abs(axis.velocity) < kSpringStopSpeed) {
        axis.position = end;
        stop(axis);
    }
}

// A flick over `seconds`: v(t) = v exp(-t / tau), x(t) = x + v tau (1 - exp(-t / tau)). Where it meets an end
// within the step, it springs from there for the rest of the step, arriving no faster than fastestArrival.
void coast(ScrollAxis& axis, float seconds) {
    const float tau = kFlingTimeConstant, v = axis.velocity;
    const float distance = v * tau * (1.0f - std::exp(-seconds / tau));
    const float target = axis.position + distance;
    if (target >= 0.0f && target <= axis.range) {
        axis.position = target;
        axis.velocity = v * std::exp(-seconds / tau);
        if (std::abs(axis.velocity) < kFlingStopSpeed) stop(axis);
        return;
    }
    const float end = target < 0.0f ? 0.0f : axis.range;
    // 1 - exp(-t / tau) = (end - x) / (v tau) at the moment it meets the end.
    const float reached = std::clamp((end - axis.position) / (v * tau), 0.0f, 0.999999f);
    const float meets = -tau * std::log(1.0f - reached);
    const float arrival = std::clamp(v * (1.0f - reached), -fastestArrival(axis), fastestArrival(axis));
    axis.position = end;
    axis.velocity = arrival;
    axis.motion = AxisMotion::Springing;
    spring(axis, std::max(seconds - meets, 0.0f));
}

}  // namespace

float rubberBand(float beyond, float limit) {
    if (limit <= 0.0f) return 0.0f;
    const float d = std::abs(beyond);
    return std::copysign(limit * d / (d + limit), beyond);
}

float unstretched(float shown, float limit) {
    if (limit <= 0.0f) return 0.0f;
    const float s = std::min(std::abs(shown), 0.999f * limit);
    return std::copysign(limit * s / (limit - s), shown);
}

void release(ScrollAxis& axis, float velocity) {
    velocity = std::clamp(velocity, -kMaxFlingSpeed, kMaxFlingSpeed);
    const float overscroll = axis.overscroll();
    if (overscroll != 0.0f) {
        axis.velocity = velocity * overscroll > 0.0f ? 0.0f : velocity;  // speed away from the content is dropped
        axis.motion = AxisMotion::Springing;
        return;
    }
    axis.velocity = velocity;
    axis.motion = AxisMotion::Flung;
    if (std::abs(velocity) < kFlingStopSpeed) stop(axis);
}

bool advance(ScrollAxis& axis, float seconds) {
    const float before = axis.position;
    if (seconds <= 0.0f) return false;
    if (axis.motion == AxisMotion::Flung) coast(axis, seconds);
    else if (axis.motion == AxisMotion::Springing) spring(axis, seconds);
    return axis.position != before;
}

}  // namespace glint
