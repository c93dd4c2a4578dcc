#pragma once
// Animations: a property that moves by itself, as CSS animations do. <animation> runs its keyframes (from, to and
// <keyframe at>) over a duration with an easing curve, repeated a count of times or forever, every other
// iteration backwards when it alternates, after a delay; `running` starts it from its beginning and stops it. While
// it runs it shows its value over the property's own (what the markup, a binding, a state or a transition gives);
// during the delay, once the last iteration ends and after it stops, the property shows its own value again.
// An <animation> inside a <state> runs while that state is on instead: from its beginning each time the state turns
// on, stopped when it turns off, as a CSS animation named under :hover runs while the pointer is over the element.
#include "widgets/easing.h"
#include "widgets/expression.h"
#include "widgets/properties.h"

#include <memory>
#include <optional>
#include <vector>

namespace glint {

enum class InteractionState;  // widgets/widget_states.h

struct Keyframe {
    float at = 0.0f;  // the fraction of an iteration, from 0 to 1
    std::optional<PropertyValue> value;  // none: the property's own value (a from or a to left out)
};

struct Animation {
    const PropertyDescriptor* property = nullptr;
    std::vector<Keyframe> keyframes;  // by `at`, the first at 0 and the last at 1
    double durationSeconds = 1.0;     // of one iteration
    double delaySeconds = 0.0;
    Easing easing;                     // applied within each interval between keyframes, as CSS does
    std::optional<int> iterations = 1;  // none: forever
    bool alternate = false;            // odd iterations run from the last keyframe back to the first
    // What starts and stops it: none runs it from the moment the UI loads; a boolean expression over data
    // (running="{player.playing}") runs it while true, from its beginning each time it turns true.
    std::shared_ptr<const Expression> runningWhen;
    // Or the state it was declared in: it runs while that state is on (setInteractionState starts and stops it).
    std::optional<InteractionState> whileState;

    // The running state: whether it runs, how long since it started, its property's own value and the value it
    // last wrote over it.
    bool running = true;
    double elapsedSeconds = 0.0;
    std::optional<PropertyValue> own;
    std::optional<PropertyValue> written;
};

// The animation's value `seconds` after it started, over the property's own value `own`; none during the delay
// and once the last iteration has ended.
std::optional<PropertyValue> animatedValue(const Animation& animation, double seconds, const PropertyValue& own);

// Whether the animation, running, still changes with time (it has not ended).
bool isInEffect(const Animation& animation);

// Moves the animation `seconds` forward and writes its value into the widget, or, once it has ended, the
// property's own value back.
void advanceAnimation(Animation& animation, Widget& widget, double seconds);

// Starts the animation from its beginning, or stops it and gives the property its own value back.
void setAnimationRunning(Animation& animation, Widget& widget, bool running);

}  // namespace glint
