#include "lighting/specular_chain.h"

#include "lighting/equirect.h"
#include "lighting/studio_environment.h"
#include "lighting_reference.h"
#include "test_probes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace glint {
namespace {

constexpr int kLevels = 5;
// The bounds of the lighting issue. Every level sums the whole 256x128 mirror; the only error is the harmonics the
// zonal filter drops (below 1e-7 of a row's weight), largest at level 1 on the studio probe's lamps (1.7%).
constexpr double kMeanRelativeErrorBound = 0.01;
constexpr double kMaxRelativeErrorBound = 0.05;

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
    std::printf("constant environment: specular chain max relative deviation %.3g (bound 1e-5)\n", worst);
    EXPECT_LT(worst, 1e-5);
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
            std::printf("%s level %d (%dx%d, roughness %.2f): vs brute force over 256x128, mean %.3f%% (bound %.0f%%), "
                        "max %.3f%% (bound %.0f%%) at (%d, %d)\n",
                        name.c_str(), k, level.width(), level.height(), roughness, 100 * error.mean,
                        100 * kMeanRelativeErrorBound, 100 * error.max, 100 * kMaxRelativeErrorBound, error.worstX, error.worstY);
            EXPECT_LT(error.mean, kMeanRelativeErrorBound) << name << " level " << k;
            EXPECT_LT(error.max, kMaxRelativeErrorBound) << name << " level " << k;
        }
    }
}

}  // namespace
}  // namespace glint
