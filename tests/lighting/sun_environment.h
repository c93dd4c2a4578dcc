#pragma once
// Synthetic outdoor environments for the accuracy tests: a sky gradient over a dim ground and a small, very bright
// sun disc that carries a chosen fraction of the luminous energy, rasterised with its exact coverage per texel.
#include "lighting_reference.h"

#include <glint/Image.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace glint::testing {

struct SunSky {
    double elevationDegrees = 10.0;
    double sunFraction = 0.8;        // of the integral of luminance over the sphere
    double diameterDegrees = 0.5;
    double azimuthDegrees = 31.0;    // from -z toward +x; off the texel grid's symmetry
};

inline std::string describe(const SunSky& sun) {
    char text[64];
    std::snprintf(text, sizeof text, "sun %.0f%% at %g deg", 100.0 * sun.sunFraction, sun.elevationDegrees);
    return text;
}

// The sun's direction in the world frame: elevation above the horizon (y up), azimuth from -z toward +x.
inline glm::dvec3 sunDirection(const SunSky& sun) {
    const double e = sun.elevationDegrees * reference::kPi / 180.0, a = sun.azimuthDegrees * reference::kPi / 180.0;
    return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

// Sky: bluish white at the horizon to deep blue at the zenith; ground: a dim brown with a little gradient, so no
// two rows of the ground are alike. Depends on the elevation only.
inline glm::dvec3 skyRadiance(glm::dvec3 direction) {
    const double up = direction.y;
    if (up < 0.0) return glm::dvec3(0.09, 0.07, 0.05) * (1.0 + 0.3 * up);
    return glm::mix(glm::dvec3(0.85, 0.9, 1.0), glm::dvec3(0.2, 0.4, 0.95), std::sqrt(up));
}

inline RadianceImage makeSky(int width, int height) {
    RadianceImage map(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) map.at(x, y) = glm::vec3(skyRadiance(reference::texelDirection(x, y, width, height)));
    }
    return map;
}

// The sky with the sun's disc over it: each texel the disc covers is the mix of sky and sun by its coverage
// (subsampled 16x16 uniformly in (u, v), weighted by sin(theta) as the texel's solid angle is). The sun's
// radiance is set so that it carries sunFraction of the map's luminous energy.
inline RadianceImage makeSunSky(const SunSky& sun, int width, int height) {
    RadianceImage map = makeSky(width, height);
    const glm::dvec3 towardSun = sunDirection(sun);
    const double radius = 0.5 * sun.diameterDegrees * reference::kPi / 180.0, cosRadius = std::cos(radius);
    const double texelAngle = 2.0 * reference::kPi / width;
    constexpr int kSubsamples = 16;
    struct Covered {
        int x, y;
        double coverage;
    };
    std::vector<Covered> covered;
    double sky = 0.0, sunSolidAngle = 0.0;
    for (int y = 0; y < height; ++y) {
        const double solidAngle = reference::texelSolidAngle(y, width, height);
        for (int x = 0; x < width; ++x) {
            const glm::dvec3 d = reference::texelDirection(x, y, width, height);
            sky += reference::luminance(map.at(x, y)) * solidAngle;
            // Only texels whose centre is within the radius plus two texels (near the pole a texel is narrow in
            // longitude, and its centre is never farther than that from its corners).
            if (glm::dot(d, towardSun) < std::cos(radius + 2.0 * texelAngle)) continue;
            double inside = 0.0, total = 0.0;
            for (int j = 0; j < kSubsamples; ++j) {
                const double theta = reference::kPi * (y + (j + 0.5) / kSubsamples) / height;
                for (int i = 0; i < kSubsamples; ++i) {
                    const double phi = 2.0 * reference::kPi * ((x + (i + 0.5) / kSubsamples) / width - 0.5);
                    const glm::dvec3 s{std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
                    total += std::sin(theta);
                    if (glm::dot(s, towardSun) >= cosRadius) inside += std::sin(theta);
                }
            }
            if (inside > 0.0) {
                covered.push_back({x, y, inside / total});
                sky -= inside / total * reference::luminance(map.at(x, y)) * solidAngle;
                sunSolidAngle += inside / total * solidAngle;
            }
        }
    }
    // Sun luminance Ls with Ls * sunSolidAngle = f / (1 - f) * (the sky's energy outside the disc); a warm white.
    const glm::dvec3 colour = glm::dvec3(1.0, 0.96, 0.88) / reference::luminance(glm::vec3(1.0f, 0.96f, 0.88f));
    const double sunLuminance = sun.sunFraction / (1.0 - sun.sunFraction) * sky / sunSolidAngle;
    for (const Covered& texel : covered) {
        const glm::dvec3 under(map.at(texel.x, texel.y));
        map.at(texel.x, texel.y) = glm::vec3((1.0 - texel.coverage) * under + texel.coverage * sunLuminance * colour);
    }
    return map;
}

}  // namespace glint::testing
