#include "lighting/src/specular_chain.h"

#include "lighting/equirect.h"
#include "lighting/studio_environment.h"
#include "lighting_reference.h"
#include "reached_error.h"
#include "test_probes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace glint {
namespace {

constexpr int kLevels = 5;

// What each level reaches against brute-force GGX over the whole 256x128 mirror, mean and max relative error per
// texel (docs/lighting.md); the test fails past test::kReachedMargin times these. Every level sums every texel,
// the brightest at their own directions (point_lights.h), so the only error is the harmonics the zonal filter
// drops (below 1e-7 of a row's weight) and rounding; largest at level 1 on the studio probe's dark wall beside
// its lamps (1.5% before the lamps' texels were taken out). The design's ceiling, which no level comes near, is
// 1% mean and 5% max.
struct ReachedLevelError {
    const char* environment;
    int level;
    double mean, max;
};
constexpr ReachedLevelError kReached[] = {
    {"studio_small_03", 1, 1.8e-5, 9.2e-4},     {"studio_small_03", 2, 1.6e-6, 1.0e-4},
    {"studio_small_03", 3, 4.1e-7, 7.7e-6},     {"studio_small_03", 4, 2.4e-7, 1.8e-6},
    {"st_fagans_interior", 1, 8.7e-7, 2.3e-5},  {"st_fagans_interior", 2, 5.3e-7, 1.0e-5},
    {"st_fagans_interior", 3, 2.8e-7, 2.4e-6},  {"st_fagans_interior", 4, 2.8e-7, 1.2e-6},
    {"venice_sunset", 1, 5.1e-7, 6.8e-6},       {"venice_sunset", 2, 4.0e-7, 1.8e-6},
    {"venice_sunset", 3, 4.9e-7, 2.0e-6},       {"venice_sunset", 4, 3.0e-7, 1.1e-6},
    {"studio (procedural)", 1, 1.8e-6, 1.1e-5}, {"studio (procedural)", 2, 8.4e-7, 4.9e-6},
    {"studio (procedural)", 3, 4.7e-7, 2.3e-6}, {"studio (procedural)", 4, 6.0e-7, 2.4e-6},
};
// Float rounding of sums over 32768 texels, below which a reached error is noise.
constexpr double kRoundingFloor = 1e-6;

const ReachedLevelError& reachedError(const std::string& environment, int level) {
    for (const ReachedLevelError& reached : kReached) {
        if (environment == reached.environment && level == reached.level) return reached;
    }
    ADD_FAILURE() << "no reached error recorded for " << environment << " level " << level;
    static const ReachedLevelError none{"", 0, 0.0, 0.0};
    return none;
}

TEST(SpecularChain, LevelSizesHalveAndLevelZeroIsTheMirror) {
    const RadianceImage mirror = makeStudioEnvironment(256, 128);
    const std::vector<RadianceImage> chain = buildSpecularChain(mirror.view(), kLevels);
    ASSERT_EQ(chain.size(), static_cast<std::size_t>(kLevels));
    for (int k = 0; k < kLevels; ++k) {
        EXPECT_EQ(chain[static_cast<std::size_t>(k)].width(), 256 >> k);
        EXPECT_EQ(chain[static_cast<std::size_t>(k)].height(), 128 >> k);
    }
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 256; ++x) ASSERT_EQ(chain[0].at(x, y), mirror.at(x, y));
    }
}

TEST(SpecularChain, SmallMirrorStillBuildsEveryLevel) {
    // 16x8 with five levels ends at 1x1: every level exists and stays finite and positive.
    const RadianceImage mirror = makeStudioEnvironment(16, 8);
    const std::vector<RadianceImage> chain = buildSpecularChain(mirror.view(), kLevels);
    ASSERT_EQ(chain.size(), static_cast<std::size_t>(kLevels));
    EXPECT_EQ(chain.back().width(), 1);
    EXPECT_EQ(chain.back().height(), 1);
    for (const RadianceImage& level : chain) {
        for (int y = 0; y < level.height(); ++y) {
            for (int x = 0; x < level.width(); ++x) {
                EXPECT_TRUE(std::isfinite(level.at(x, y).g) && level.at(x, y).g > 0.0f) << level.width() << "x" << level.height();
            }
        }
    }
}

TEST(SpecularChain, RoughnessZeroIsTheMirrorResampled) {
    const RadianceImage mirror = makeStudioEnvironment(128, 64);
    RadianceImage same(128, 64);
    prefilterGgx(mirror.view(), 0.0f, same.view());
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 128; ++x) ASSERT_EQ(same.at(x, y), mirror.at(x, y));
    }
    RadianceImage half(64, 32);
    RadianceImage resampled(64, 32);
    prefilterGgx(mirror.view(), 0.0f, half.view());
    equirect::resample(mirror.view(), resampled.view());
    EXPECT_EQ(reference::relativeError(half.view(), resampled.view()).max, 0.0);
}

TEST(SpecularChain, ConstantEnvironmentStaysConstant) {
    const RadianceImage constant(128, 64, glm::vec3(0.5f, 1.0f, 7.0f));
    const std::vector<RadianceImage> chain = buildSpecularChain(constant.view(), kLevels);
    double worst = 0.0;
    for (const RadianceImage& level : chain) {
        worst = std::max(worst, reference::relativeError(level.view(), RadianceImage(level.width(), level.height(), glm::vec3(0.5f, 1.0f, 7.0f)).view()).max);
    }
    // Reached: 3.0e-7.
    std::printf("constant environment: specular chain max relative deviation %.2g (bound 1e-6)\n", worst);
    EXPECT_LT(worst, 1e-6);
}

TEST(SpecularChain, EachLevelMatchesBruteForceGgxOverTheFullSource) {
    std::vector<std::pair<std::string, RadianceImage>> environments;
    for (const testing::Probe& probe : testing::kProbes) environments.emplace_back(probe.name, testing::loadProbe(probe));
    environments.emplace_back("studio (procedural)", makeStudioEnvironment(256, 128));
    for (const auto& [name, mirror] : environments) {
        const std::vector<RadianceImage> chain = buildSpecularChain(mirror.view(), kLevels);
        for (int k = 1; k < kLevels; ++k) {
            const RadianceImage& level = chain[static_cast<std::size_t>(k)];
            const double roughness = static_cast<double>(k) / (kLevels - 1);
            RadianceImage expected(level.width(), level.height());
            reference::ggx(mirror.view(), roughness, expected.view());
            const reference::RelativeError error = reference::relativeError(level.view(), expected.view());
            const ReachedLevelError& reached = reachedError(name, k);
            const double meanBound = test::boundForReached(reached.mean, kRoundingFloor);
            const double maxBound = test::boundForReached(reached.max, kRoundingFloor);
            std::printf("%s level %d (%dx%d, roughness %.2f): vs brute force over 256x128, mean %.2g (bound %.2g), "
                        "max %.2g (bound %.2g) at (%d, %d)\n",
                        name.c_str(), k, level.width(), level.height(), roughness, error.mean, meanBound, error.max,
                        maxBound, error.worstX, error.worstY);
            EXPECT_LT(error.mean, meanBound) << name << " level " << k;
            EXPECT_LT(error.max, maxBound) << name << " level " << k;
        }
    }
}

}  // namespace
}  // namespace glint
