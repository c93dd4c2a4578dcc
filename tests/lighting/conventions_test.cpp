// Pins the frame, the equirect layout and the SH order together: a small bright light at each axis in turn
// must light the texel the convention names, give the SH coefficients the matching sign, and make the diffuse
// map brightest where the normal faces it (CONVENTIONS.md).
#include "lighting/diffuse_map.h"
#include "lighting/equirect.h"
#include "lighting/src/sh9.h"

#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

namespace glint {
namespace {

constexpr int kWidth = 128;
constexpr int kHeight = 64;

// A dim uniform background plus a bright disc of 6 degrees radius around `light`.
RadianceImage environmentWithLight(glm::vec3 light) {
    RadianceImage map(kWidth, kHeight, glm::vec3(0.01f));
    const equirect::Tables tables = equirect::Tables::build(kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            if (glm::dot(tables.texelDirections[static_cast<std::size_t>(y) * kWidth + x], light) > std::cos(0.105f)) {
                map.at(x, y) = glm::vec3(100.0f);
            }
        }
    }
    return map;
}

glm::ivec2 brightestTexel(RadianceView map) {
    glm::ivec2 best(0);
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) {
            if (map.at(x, y).g > map.at(best.x, best.y).g) best = {x, y};
        }
    }
    return best;
}

struct AxisCase {
    const char* name;
    glm::vec3 direction;
    glm::vec2 expectedUv;  // where CONVENTIONS.md puts it
    // Expected sign of L11 (x), L1-1 (y), L10 (z).
    int signX, signY, signZ;
};

class ConventionsPinned : public ::testing::TestWithParam<AxisCase> {};

TEST_P(ConventionsPinned, LightAtAxisLightsTheNamedTexelShAndDiffuse) {
    const AxisCase& axis = GetParam();
    const RadianceImage map = environmentWithLight(axis.direction);

    // The texel the convention names is lit (for +y the whole top row is the pole).
    const int expectedX = std::min(kWidth - 1, static_cast<int>(axis.expectedUv.x * kWidth));
    const int expectedY = std::min(kHeight - 1, static_cast<int>(axis.expectedUv.y * kHeight));
    EXPECT_GT(map.at(expectedX, expectedY).g, 50.0f) << axis.name << ": texel (" << expectedX << ", " << expectedY << ") is dark";
    EXPECT_GT(glm::dot(equirect::directionFromUv(axis.expectedUv), axis.direction), 0.999f);

    const SphericalHarmonics9 sh = projectSh9(map.view());
    const float l11 = sh.coefficients[3].g;
    const float l1m1 = sh.coefficients[1].g;
    const float l10 = sh.coefficients[2].g;
    std::printf("light at %s: L11(x) %+.4f, L1-1(y) %+.4f, L10(z) %+.4f\n", axis.name, l11, l1m1, l10);
    const auto sign = [](float value) { return std::abs(value) < 1e-3f ? 0 : (value > 0 ? 1 : -1); };
    EXPECT_EQ(sign(l11), axis.signX) << axis.name;
    EXPECT_EQ(sign(l1m1), axis.signY) << axis.name;
    EXPECT_EQ(sign(l10), axis.signZ) << axis.name;

    RadianceImage diffuse(32, 16);
    convolveDiffuse(map.view(), diffuse.view());
    const glm::ivec2 brightest = brightestTexel(diffuse.view());
    const glm::vec3 brightestNormal =
        equirect::directionFromUv({(static_cast<float>(brightest.x) + 0.5f) / 32.0f, (static_cast<float>(brightest.y) + 0.5f) / 16.0f});
    const float angleDegrees = glm::degrees(std::acos(std::min(1.0f, glm::dot(brightestNormal, axis.direction))));
    std::printf("light at %s: brightest diffuse texel (%d, %d), %.2f degrees from the light (bound 12: one texel and a half)\n",
                axis.name, brightest.x, brightest.y, angleDegrees);
    EXPECT_LT(angleDegrees, 12.0f) << axis.name;
}

INSTANTIATE_TEST_SUITE_P(Axes, ConventionsPinned,
                         ::testing::Values(AxisCase{"+x", {1, 0, 0}, {0.75f, 0.5f}, 1, 0, 0},
                                           AxisCase{"+y", {0, 1, 0}, {0.3f, 0.0f}, 0, 1, 0},
                                           AxisCase{"+z", {0, 0, 1}, {0.0f, 0.5f}, 0, 0, 1},
                                           AxisCase{"-z", {0, 0, -1}, {0.5f, 0.5f}, 0, 0, -1}),
                         [](const ::testing::TestParamInfo<AxisCase>& param) {
                             const std::string name = param.param.name;
                             return std::string(name[0] == '+' ? "Plus" : "Minus") + static_cast<char>(std::toupper(name[1]));
                         });

}  // namespace
}  // namespace glint
