#pragma once
// How a scroll view's content moves along one axis, apart from the tree: a drag past either end stretches a
// bounded rubber band, a flick coasts with exponential deceleration, and an overscroll springs back with a
// critically damped spring. Each step is the exact solution of its motion over the step, so a motion advanced in
// any steps lands where its closed form says (tests/widgets/scroll_view_test.cpp holds both).
#include <glm/vec2.hpp>

#include <algorithm>
#include <limits>

namespace glint {

// A flick's speed falls by a factor e every kFlingTimeConstant seconds: released at v, the content coasts
// v * tau * (1 - exp(-t / tau)) in t seconds and v * tau in all (tau = 0.325 s, as Android's and Ariya Hidayat's
// kinetic scrolling use).
inline constexpr float kFlingTimeConstant = 0.325f;
// A flick ends when it is slower than this (pixels per second): kFlingStopSpeed * tau = 0.65 px short of rest.
inline constexpr float kFlingStopSpeed = 2.0f;
// No flick is faster than this (pixels per second).
inline constexpr float kMaxFlingSpeed = 8000.0f;
// The spring that brings an overscroll back: critically damped with this angular frequency (1/s), so that from
// rest at o0 the overscroll is o0 * (1 + w t) * exp(-w t): under 1% of it after 0.47 s.
inline constexpr float kSpringRate = 14.0f;
// The farthest content goes past an end, as a fraction of the viewport along the axis: a drag beyond the end by d
// shows limit * d / (d + limit), and a flick reaches an end at most at the speed whose spring peaks at the limit.
inline constexpr float kOverscrollLimitFraction = 0.2f;
// The spring is done when the overscroll is under this many pixels and slower than kSpringStopSpeed.
inline constexpr float kSpringStopDistance = 0.1f;
inline constexpr float kSpringStopSpeed = 5.0f;

enum class AxisMotion {
    Still,      // at rest within the ends
    Held,       // a pointer drags it
    Flung,      // coasting after a flick
    Springing,  // past an end, springing back to it
};

struct ScrollAxis {
    float position = 0.0f;  // pixels the content is scrolled by; past [0, range] while overscrolled
    float velocity = 0.0f;  // of position, pixels per second
    AxisMotion motion = AxisMotion::Still;
    // How far it can scroll: the content's extent less the viewport's, from the last layout (unbounded before).
    float range = std::numeric_limits<float>::infinity();
    float viewport = 0.0f;  // the viewport's extent (last layout)

    float overscrollLimit() const { return kOverscrollLimitFraction * viewport; }
    // How far past an end the position is: negative before the start, 0 within the ends.
    float overscroll() const { return position - std::clamp(position, 0.0f, range); }
    // What scroll-x and scroll-y read: the position held within the ends.
    float offset() const { return std::clamp(position, 0.0f, range); }
};

enum class ScrollDirection { Vertical, Horizontal, Both };

// The scroll bar shows while the content moves and for kScrollBarHoldSeconds after, then fades out over
// kScrollBarFadeSeconds.
inline constexpr double kScrollBarHoldSeconds = 0.6;
inline constexpr double kScrollBarFadeSeconds = 0.3;

// A scroll view's state: what it scrolls along, each axis's motion, and when it last moved (for its bar).
struct ScrollState {
    ScrollDirection direction = ScrollDirection::Vertical;
    ScrollAxis x, y;
    glm::vec2 shown{0.0f};  // the whole pixels the children are laid out shifted by (last layout)
    double secondsSinceMoved = std::numeric_limits<double>::infinity();  // the bar starts hidden

    bool scrollsX() const { return direction != ScrollDirection::Vertical; }
    bool scrollsY() const { return direction != ScrollDirection::Horizontal; }
    bool moving() const { return x.motion != AxisMotion::Still || y.motion != AxisMotion::Still; }
    float barOpacity() const {
        if (moving() || secondsSinceMoved <= kScrollBarHoldSeconds) return 1.0f;
        return static_cast<float>(std::max(0.0, 1.0 - (secondsSinceMoved - kScrollBarHoldSeconds) / kScrollBarFadeSeconds));
    }
};

// The overscroll a drag `beyond` pixels past an end shows (same sign), bounded by `limit`.
float rubberBand(float beyond, float limit);
// What drag the overscroll `shown` came from: rubberBand's inverse, for a drag that resumes past an end.
float unstretched(float shown, float limit);

// A pointer let go of the axis moving at `velocity` (of position): past an end it springs back (speed away from
// the content dropped, so the overscroll never passes the limit), else it coasts, or stays when too slow.
void release(ScrollAxis& axis, float velocity);

// Moves a flung or springing axis `seconds` on; true when the position changed.
bool advance(ScrollAxis& axis, float seconds);

}  // namespace glint
