#pragma once
// Easing curves for transitions, as CSS defines them: a cubic Bezier from (0,0) to (1,1) through two control
// points (CSS Easing Functions Level 1, section 3.2). The named curves are the CSS keywords' control points.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace glint {

struct Easing {
    float x1 = 0.0f, y1 = 0.0f, x2 = 1.0f, y2 = 1.0f;  // linear by default
};

// "linear", "ease", "ease-in", "ease-out", "ease-in-out" or "cubic-bezier(x1, y1, x2, y2)" with x1 and x2 in
// [0, 1] (so that time never runs backwards); spaces are allowed only around the numbers.
std::optional<Easing> parseEasing(std::string_view text);
std::span<const std::string_view> easingNames();
// What an easing that `text` is not should have been: "expected linear, ease, ..." with a did-you-mean, the one
// wording every reader of an easing reports.
std::string easingExpected(std::string_view text);

// The eased progress at time fraction `t` in [0, 1]: y where the curve's x equals t.
float easedProgress(const Easing& easing, float t);

}  // namespace glint
