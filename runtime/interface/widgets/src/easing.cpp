#include "widgets/easing.h"

#include "widgets/property_values.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace glint {
namespace {

struct NamedEasing {
    std::string_view name;
    Easing easing;
};

constexpr std::array kNamedEasings = {
    NamedEasing{"linear", {0.0f, 0.0f, 1.0f, 1.0f}},        NamedEasing{"ease", {0.25f, 0.1f, 0.25f, 1.0f}},
    NamedEasing{"ease-in", {0.42f, 0.0f, 1.0f, 1.0f}},      NamedEasing{"ease-out", {0.0f, 0.0f, 0.58f, 1.0f}},
    NamedEasing{"ease-in-out", {0.42f, 0.0f, 0.58f, 1.0f}},
};

constexpr std::array<std::string_view, 6> kEasingNames = {"linear",      "ease",        "ease-in",
                                                          "ease-out",    "ease-in-out", "cubic-bezier"};

// One coordinate of the Bezier with end points 0 and 1: 3(1-t)^2 t p1 + 3(1-t) t^2 p2 + t^3.
double bezier(double t, double p1, double p2) {
    const double u = 1.0 - t;
    return 3.0 * u * u * t * p1 + 3.0 * u * t * t * p2 + t * t * t;
}
double bezierSlope(double t, double p1, double p2) {
    const double u = 1.0 - t;
    return 3.0 * u * u * p1 + 6.0 * u * t * (p2 - p1) + 3.0 * t * t * (1.0 - p2);
}

std::string_view trimmed(std::string_view text) {
    const std::size_t start = text.find_first_not_of(' ');
    if (start == std::string_view::npos) return {};
    const std::size_t end = text.find_last_not_of(' ');
    return text.substr(start, end - start + 1);
}

}  // namespace

std::optional<Easing> parseEasing(std::string_view text) {
    for (const NamedEasing& named : kNamedEasings) {
        if (named.name == text) return named.easing;
    }
    constexpr std::string_view kOpen = "cubic-bezier(";
    if (!text.starts_with(kOpen) || !text.ends_with(')')) return std::nullopt;
    std::string_view arguments = text.substr(kOpen.size(), text.size() - kOpen.size() - 1);
    std::array<float, 4> numbers{};
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        const std::size_t comma = arguments.find(',');
        if ((comma == std::string_view::npos) != (i + 1 == numbers.size())) return std::nullopt;
        const std::optional<float> number = parseNumber(trimmed(arguments.substr(0, comma)));
        if (!number) return std::nullopt;
        numbers[i] = *number;
        arguments = comma == std::string_view::npos ? std::string_view{} : arguments.substr(comma + 1);
    }
    if (numbers[0] < 0.0f || numbers[0] > 1.0f || numbers[2] < 0.0f || numbers[2] > 1.0f) return std::nullopt;
    return Easing{numbers[0], numbers[1], numbers[2], numbers[3]};
}

std::span<const std::string_view> easingNames() { return kEasingNames; }

std::string easingExpected(std::string_view text) {
    return "expected linear, ease, ease-in, ease-out, ease-in-out or cubic-bezier(x1, y1, x2, y2) with x1 and x2 "
           "from 0 to 1" + didYouMean(text, easingNames());
}

float easedProgress(const Easing& easing, float t) {
    const double x = std::clamp(static_cast<double>(t), 0.0, 1.0);
    // x(s) is monotonic on [0, 1] because x1 and x2 lie in [0, 1]: Newton's method from s = x converges in a few
    // steps on smooth curves; bisection takes over where the slope vanishes.
    double s = x;
    for (int i = 0; i < 8; ++i) {
        const double error = bezier(s, easing.x1, easing.x2) - x;
        const double slope = bezierSlope(s, easing.x1, easing.x2);
        if (std::abs(error) < 1e-7) return static_cast<float>(bezier(s, easing.y1, easing.y2));
        if (std::abs(slope) < 1e-6) break;
        s = std::clamp(s - error / slope, 0.0, 1.0);
    }
    double low = 0.0, high = 1.0;
    s = x;
    for (int i = 0; i < 60; ++i) {
        if (bezier(s, easing.x1, easing.x2) < x) {
            low = s;
        } else {
            high = s;
        }
        s = 0.5 * (low + high);
    }
    return static_cast<float>(bezier(s, easing.y1, easing.y2));
}

}  // namespace glint
