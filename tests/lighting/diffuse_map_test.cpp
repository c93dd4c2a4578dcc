#include "lighting/diffuse_map.h"

#include "lighting/environment_baker.h"
#include "lighting/equirect.h"
#include "lighting/src/sh9.h"
#include "lighting/studio_environment.h"
#include "lighting_reference.h"
#include "reached_error.h"
#include "test_probes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

namespace glint {
namespace {

constexpr int kDiffuseWidth = 64;
constexpr int kDiffuseHeight = 32;

struct Environment {
    std::string name;
    RadianceImage radiance;
};

// The shipped 256x128 probes and the procedural studio at that size.
std::vector<Environment> shippedEnvironments() {
    std::vector<Environment> list;
    for (const testing::Probe& probe : testing::kProbes) list.push_back({probe.name, testing::loadProbe(probe)});
    list.push_back({"studio (procedural)", makeStudioEnvironment(256, 128)});
    return list;
}

// Sources four times as wide as the baker's 256x128 copy, so that the baked map is compared with an integral
// over texels it never saw: the 1024x512 originals of the shipped probes where they are (beside the
// repository, in ../shared/data/probes/), and in every checkout the procedural studio evaluated at 1024x512.
std::vector<Environment> fullResolutionEnvironments() {
    std::vector<Environment> list;
    const std::string directory = GLINT_SOURCE_DIR "/../shared/data/probes/";
    for (const char* file : {"studio_small_03_1k.hdr", "st_fagans_interior_1k.hdr", "venice_sunset_1k.exr"}) {
        if (!std::filesystem::exists(directory + file)) continue;
        Result<RadianceImage> probe = loadEnvironmentImage(directory + file);
        EXPECT_TRUE(probe.ok()) << probe.error();
        if (probe.ok()) list.push_back({file, std::move(probe).value()});
    }
    list.push_back({"studio (procedural)", makeStudioEnvironment(1024, 512)});
    return list;
}

// What the test reached, looked up by environment name.
struct ReachedError {
    const char* environment;
    double mean, max;
};

template <std::size_t N>
const ReachedError& reachedFor(const ReachedError (&table)[N], const std::string& environment) {
    for (const ReachedError& reached : table) {
        if (environment == reached.environment) return reached;
    }
    ADD_FAILURE() << "no reached error recorded for " << environment;
    static const ReachedError none{"", 0.0, 0.0};
    return none;
}

TEST(DiffuseMap, ConvolutionEqualsBruteForceSumOverTheSameTexels) {
    // The zonal filter sums the same texels with the same solid angles and clamp, the brightest texels at their
    // own directions (point_lights.h); what it leaves out are the longitude harmonics of a row pair's kernel below
    // 1e-7 of the output row's weight (zonal_filter.cpp) and float rounding. 192 wide takes the path for widths
    // that are not powers of two. Reached: the largest max relative error over the three source widths (the mean
    // is not bounded here); before the bright texels were taken out, 2.0e-5 on the studio probe.
    constexpr ReachedError kReached[] = {
        {"studio_small_03", 0.0, 4.3e-6},
        {"st_fagans_interior", 0.0, 2.7e-6},
        {"venice_sunset", 0.0, 1.4e-6},
        {"studio (procedural)", 0.0, 2.8e-6},
    };
    for (const Environment& environment : shippedEnvironments()) {
        const double bound = test::boundForReached(reachedFor(kReached, environment.name).max);
        for (int width : {256, 128, 192}) {
            RadianceImage source(width, width / 2);
            equirect::resample(environment.radiance.view(), source.view());
            RadianceImage expected(kDiffuseWidth, kDiffuseHeight);
            reference::diffuse(source.view(), expected.view());
            RadianceImage actual(kDiffuseWidth, kDiffuseHeight);
            convolveDiffuse(source.view(), actual.view());
            const reference::RelativeError error = reference::relativeError(actual.view(), expected.view());
            std::printf("%s: convolveDiffuse vs brute force over the same %dx%d texels: mean %.2g, max %.2g (bound %.2g)\n",
                        environment.name.c_str(), width, width / 2, error.mean, error.max, bound);
            EXPECT_LT(error.max, bound) << environment.name << " from " << width << " wide";
        }
    }
}

// The baked 64x32 map (the convolution of the baker's 256x128 copy) against the cosine integral over every texel
// of a 1024x512 source, mean and max relative error per texel. The design's ceiling (the lighting issue's bound)
// is 1% mean and 3% max; the test bounds what the baker reaches, never above the ceiling (on the studio probe three
// times the max would be). Copies of 512x256 and 128x64, SH9 and the seed's approximation are printed beside it
// as findings.
TEST(DiffuseMap, BakedMapMatchesTheIntegralOverA1024x512Source) {
    constexpr double kMeanCeiling = 0.01, kMaxCeiling = 0.03;
    // Before the bright texels were taken out (point_lights.h): studio 2.4e-4 / 1.44e-2, st_fagans 2.5e-4 / 2.9e-3,
    // venice 3.1e-4 / 2.5e-3.
    constexpr ReachedError kReached[] = {
        {"studio_small_03_1k.hdr", 1.08e-4, 2.02e-3},
        {"st_fagans_interior_1k.hdr", 1.03e-4, 8.0e-4},
        {"venice_sunset_1k.exr", 7.0e-5, 4.6e-4},
        {"studio (procedural)", 8.8e-5, 9.7e-4},
    };
    for (const Environment& environment : fullResolutionEnvironments()) {
        const RadianceView full = environment.radiance.view();
        RadianceImage expected(kDiffuseWidth, kDiffuseHeight);
        reference::diffuse(full, expected.view());
        const EnvironmentMaps maps = bakeEnvironment(full, BakeSettings{}, Orientation());
        auto convolutionOfACopy = [&](int width) {
            RadianceImage copy(width, width / 2);
            equirect::resample(full, copy.view());
            RadianceImage diffuse(kDiffuseWidth, kDiffuseHeight);
            convolveDiffuse(copy.view(), diffuse.view());
            return reference::relativeError(diffuse.view(), expected.view());
        };
        RadianceImage fromSh9(kDiffuseWidth, kDiffuseHeight);
        diffuseFromSh9(projectSh9(full), fromSh9.view());
        RadianceImage seed(kDiffuseWidth, kDiffuseHeight);
        seedApproxDiffuse(full, seed.view());

        const reference::RelativeError baked = reference::relativeError(maps.diffuse.view(), expected.view());
        const reference::RelativeError finer = convolutionOfACopy(512);
        const reference::RelativeError coarser = convolutionOfACopy(128);
        const reference::RelativeError sh9 = reference::relativeError(fromSh9.view(), expected.view());
        const reference::RelativeError seedError = reference::relativeError(seed.view(), expected.view());
        const ReachedError& reached = reachedFor(kReached, environment.name);
        const double meanBound = std::min(test::boundForReached(reached.mean), kMeanCeiling);
        const double maxBound = std::min(test::boundForReached(reached.max), kMaxCeiling);
        std::printf("%s: 64x32 diffuse vs brute force over 1024x512, relative error per texel (mean / max):\n"
                    "  baked (convolution of 256x128)  %7.4f%% / %7.4f%%  (bound %.4f%% / %.4f%%)\n"
                    "  convolution of 512x256          %7.4f%% / %7.4f%%  (finding)\n"
                    "  convolution of 128x64           %7.3f%% / %7.3f%%  (finding)\n"
                    "  SH9                             %7.1f%% / %7.1f%%  (finding)\n"
                    "  seed 8x8 + 2x2 box              %7.1f%% / %7.1f%%  (finding)\n",
                    environment.name.c_str(), 100 * baked.mean, 100 * baked.max, 100 * meanBound, 100 * maxBound,
                    100 * finer.mean, 100 * finer.max, 100 * coarser.mean, 100 * coarser.max, 100 * sh9.mean,
                    100 * sh9.max, 100 * seedError.mean, 100 * seedError.max);
        EXPECT_LT(baked.mean, meanBound) << environment.name;
        EXPECT_LT(baked.max, maxBound) << environment.name << " worst texel (" << baked.worstX << ", " << baked.worstY
                                       << ")";
    }
}

TEST(DiffuseMap, ConstantEnvironmentGivesItsRadiance) {
    // (1 / pi) integral of L max(0, n.l) dOmega = L for a constant L.
    const RadianceImage constant(128, 64, glm::vec3(0.25f, 1.0f, 4.0f));
    RadianceImage diffuse(kDiffuseWidth, kDiffuseHeight);
    convolveDiffuse(constant.view(), diffuse.view());
    RadianceImage sh9(kDiffuseWidth, kDiffuseHeight);
    diffuseFromSh9(projectSh9(constant.view()), sh9.view());
    const reference::RelativeError error = reference::relativeError(diffuse.view(), RadianceImage(kDiffuseWidth, kDiffuseHeight, glm::vec3(0.25f, 1.0f, 4.0f)).view());
    const reference::RelativeError sh9Error = reference::relativeError(sh9.view(), RadianceImage(kDiffuseWidth, kDiffuseHeight, glm::vec3(0.25f, 1.0f, 4.0f)).view());
    // Reached: 1.5e-4 and 1.3e-4 (the cosine lobe sampled at 128x64 texel centres).
    const double convolutionBound = test::boundForReached(1.5e-4), sh9Bound = test::boundForReached(1.3e-4);
    std::printf("constant environment: convolution max relative error %.2g (bound %.2g), SH9 %.2g (bound %.2g)\n",
                error.max, convolutionBound, sh9Error.max, sh9Bound);
    EXPECT_LT(error.max, convolutionBound);
    EXPECT_LT(sh9Error.max, sh9Bound);
}

TEST(DiffuseMap, Sh9DiffuseIsClampedAtZero) {
    // A single bright texel rings negative on the far side in SH9; the map must not.
    RadianceImage map(64, 32, glm::vec3(0.0f));
    map.at(16, 16) = glm::vec3(1000.0f);
    const SphericalHarmonics9 sh = projectSh9(map.view());
    RadianceImage diffuse(32, 16);
    diffuseFromSh9(sh, diffuse.view());
    float lowest = 1.0f;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 32; ++x) lowest = std::min({lowest, diffuse.at(x, y).r, diffuse.at(x, y).g, diffuse.at(x, y).b});
    }
    EXPECT_GE(lowest, 0.0f);
}

}  // namespace
}  // namespace glint
