#pragma once
// The sRGB transfer function (IEC 61966-2-1), the one place Glint converts between display and linear values, and the
// relative luminance WCAG 2's contrast ratio is taken between.
#include <glm/vec3.hpp>

#include <cmath>

namespace glint {

inline float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

inline float linearToSrgb(float linear) {
    return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

inline glm::vec3 srgbToLinear(glm::vec3 encoded) {
    return {srgbToLinear(encoded.r), srgbToLinear(encoded.g), srgbToLinear(encoded.b)};
}

// WCAG 2's relative luminance of a linear sRGB colour.
inline float relativeLuminance(glm::vec3 linear) { return 0.2126f * linear.r + 0.7152f * linear.g + 0.0722f * linear.b; }

// The luminance whose contrast against black and against white is the same, sqrt(1.05 * 0.05) - 0.05: text at or
// above it reads best on a dark ground, darker text on a light one.
inline constexpr float kMidLuminance = 0.17912878f;

}  // namespace glint
