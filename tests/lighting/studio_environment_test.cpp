#include "lighting/studio_environment.h"

#include "lighting/equirect.h"
#include "lighting_reference.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace glint {
namespace {

TEST(StudioEnvironment, IsLitNotFlat) {
    const RadianceImage studio = makeStudioEnvironment(256, 128);
    double lowest = 1e30;
    double highest = 0.0;
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 256; ++x) {
            const double luminance = reference::luminance(studio.at(x, y));
            lowest = std::min(lowest, luminance);
            highest = std::max(highest, luminance);
        }
    }
    std::printf("studio luminance: min %.3f, max %.2f, ratio %.0f (bound > 20); brightest within 6-12: %s\n", lowest,
                highest, highest / lowest, highest >= 6.0 && highest <= 12.0 ? "yes" : "no");
    EXPECT_GT(lowest, 0.0);
    EXPECT_GT(highest / lowest, 20.0);
    EXPECT_GE(highest, 6.0);
    EXPECT_LE(highest, 12.0);
}

TEST(StudioEnvironment, KeyLightIsUpperFrontLeft) {
    // A chrome widget facing the viewer mirrors +z, so the key light must sit in the front hemisphere.
    const RadianceImage studio = makeStudioEnvironment(256, 128);
    int bestX = 0;
    int bestY = 0;
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 256; ++x) {
            if (reference::luminance(studio.at(x, y)) > reference::luminance(studio.at(bestX, bestY))) {
                bestX = x;
                bestY = y;
            }
        }
    }
    const glm::dvec3 d = reference::texelDirection(bestX, bestY, 256, 128);
    std::printf("brightest texel (%d, %d), direction (%.2f, %.2f, %.2f): expected x < 0, y > 0, z > 0\n", bestX, bestY, d.x,
                d.y, d.z);
    EXPECT_LT(d.x, 0.0);
    EXPECT_GT(d.y, 0.0);
    EXPECT_GT(d.z, 0.0);
}

TEST(StudioEnvironment, FloorIsDarkerThanCeilingAndSomethingLightsTheBack) {
    const RadianceImage studio = makeStudioEnvironment(256, 128);
    double upper = 0.0;
    double lower = 0.0;
    double backBrightest = 0.0;
    double frontRightBrightest = 0.0;
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 256; ++x) {
            const double luminance = reference::luminance(studio.at(x, y));
            const double solidAngle = reference::texelSolidAngle(y, 256, 128);
            const glm::dvec3 d = reference::texelDirection(x, y, 256, 128);
            (y < 64 ? upper : lower) += luminance * solidAngle;
            if (d.z < -0.3) backBrightest = std::max(backBrightest, luminance);
            if (d.z > 0.2 && d.x > 0.5) frontRightBrightest = std::max(frontRightBrightest, luminance);
        }
    }
    std::printf("mean luminance above the horizon %.3f, below %.3f; brightest behind (-z) %.2f; front-right %.2f\n",
                upper / (2 * reference::kPi), lower / (2 * reference::kPi), backBrightest, frontRightBrightest);
    EXPECT_LT(lower, 0.5 * upper);
    EXPECT_GT(backBrightest, 5.0);
    EXPECT_GT(frontRightBrightest, 5.0);
}

TEST(StudioEnvironment, IsDeterministic) {
    const RadianceImage a = makeStudioEnvironment(64, 32);
    const RadianceImage b = makeStudioEnvironment(64, 32);
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 64; ++x) ASSERT_EQ(a.at(x, y), b.at(x, y));
    }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

TEST(AreaLightEnvironment, IsTheStudioKeyLightAloneInTheDark) {
    const RadianceImage studio = makeStudioEnvironment(256, 128);
    const RadianceImage area = makeAreaLightEnvironment(256, 128);
    int lit = 0, matchingKey = 0;
    double sum = 0.0;
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 256; ++x) {
            const glm::vec3 r = area.at(x, y);
            if (glm::length(r) == 0.0f) continue;
            ++lit;
            sum += reference::luminance(r);
            // The studio is the brightest of its room and lights, texel by texel: it shows the key wherever the key
            // outshines the room (everywhere but the light's soft edge) and never less than it.
            const glm::vec3 s = studio.at(x, y);
            const bool outshines = reference::luminance(r) > 1.0;
            if (outshines ? glm::length(s - r) < 1e-4f * glm::length(r) : glm::all(glm::greaterThanEqual(s, r))) ++matchingKey;
            const glm::dvec3 d = reference::texelDirection(x, y, 256, 128);
            EXPECT_TRUE(d.x < 0.0 && d.y > 0.0 && d.z > 0.0) << "light at (" << x << ", " << y << ") outside the key";
        }
    }
    std::printf("area light: %d of %d texels lit (%.1f%%), mean lit luminance %.2f, %d match the studio's key\n", lit,
                256 * 128, 100.0 * lit / (256 * 128), sum / std::max(lit, 1), matchingKey);
    EXPECT_GT(lit, 256 * 128 / 100) << "the light is too small to see";
    EXPECT_LT(lit, 256 * 128 / 10) << "a single area light, not a lit room";
    EXPECT_EQ(matchingKey, lit);
    EXPECT_TRUE(makeBuiltInEnvironment("area-light", 16, 8));
    EXPECT_FALSE(makeBuiltInEnvironment("area-lights", 16, 8));
}

}  // namespace
}  // namespace glint
