#include "lighting/diffuse_map.h"

#include "lighting/environment_baker.h"
#include "lighting/equirect.h"
#include "lighting/sh9.h"
#include "lighting/studio_environment.h"
#include "lighting_reference.h"
#include "test_probes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace glint {
namespace {

constexpr int kDiffuseWidth = 64;
constexpr int kDiffuseHeight = 32;

struct Environment {
    std::string name;
    RadianceImage radiance;  // 256x128: the full resolution a clean clone has
};

std::vector<Environment> environments() {
    std::vector<Environment> list;
    for (const testing::Probe& probe : testing::kProbes) list.push_back({probe.name, testing::loadProbe(probe)});
    list.push_back({"studio (procedural)", makeStudioEnvironment(256, 128)});
    return list;
}

TEST(DiffuseMap, ConvolutionEqualsBruteForceSumOverTheSameTexels) {
    // The zonal filter sums the same texels with the same solid angles and clamp; what it leaves out are the
    // longitude harmonics of a row pair's kernel below 1e-7 of the output row's weight (zonal_filter.cpp) and
    // float rounding, 3.5e-5 at most on the studio probe's lamps. 192 wide takes the path for widths that are
    // not powers of two.
    for (const Environment& environment : environments()) {
        for (int width : {256, 128, 192}) {
            RadianceImage source(width, width / 2);
            equirect::resample(environment.radiance.view(), source.view());
            RadianceImage expected(kDiffuseWidth, kDiffuseHeight);
            reference::diffuse(source.view(), expected.view());
            RadianceImage actual(kDiffuseWidth, kDiffuseHeight);
            convolveDiffuse(source.view(), actual.view());
            const reference::RelativeError error = reference::relativeError(actual.view(), expected.view());
            std::printf("%s: convolveDiffuse vs brute force over the same %dx%d texels: mean %.2g, max %.2g (bound 1e-4)\n",
                        environment.name.c_str(), width, width / 2, error.mean, error.max);
            EXPECT_LT(error.max, 1e-4) << environment.name << " from " << width << " wide";
        }
    }
}

// The bound of the lighting issue: 1% mean, 3% max relative error per texel of the 64x32 map against the
// cosine integral over the full-resolution environment. The baker convolves a 256x128 copy; in a clean clone
// the shipped probes are 256x128, so that is exact here and the 1024x512 test below measures the copy's cost.
// A 128x64 source, SH9 and the seed's approximation are printed beside it as findings.
TEST(DiffuseMap, ConvolutionMatchesFullResolutionIntegral) {
    for (const Environment& environment : environments()) {
        RadianceImage expected(kDiffuseWidth, kDiffuseHeight);
        reference::diffuse(environment.radiance.view(), expected.view());

        RadianceImage convolved(kDiffuseWidth, kDiffuseHeight);
        convolveDiffuse(environment.radiance.view(), convolved.view());
        RadianceImage coarse(128, 64);
        equirect::resample(environment.radiance.view(), coarse.view());
        RadianceImage fromCoarse(kDiffuseWidth, kDiffuseHeight);
        convolveDiffuse(coarse.view(), fromCoarse.view());
        RadianceImage fromSh9(kDiffuseWidth, kDiffuseHeight);
        diffuseFromSh9(projectSh9(environment.radiance.view()), fromSh9.view());
        RadianceImage seed(kDiffuseWidth, kDiffuseHeight);
        seedApproxDiffuse(environment.radiance.view(), seed.view());

        const reference::RelativeError convolution = reference::relativeError(convolved.view(), expected.view());
        const reference::RelativeError coarseError = reference::relativeError(fromCoarse.view(), expected.view());
        const reference::RelativeError sh9 = reference::relativeError(fromSh9.view(), expected.view());
        const reference::RelativeError seedError = reference::relativeError(seed.view(), expected.view());
        std::printf("%s: 64x32 diffuse vs brute force over 256x128, relative error per texel (mean / max):\n"
                    "  convolution of 256x128   %7.4f%% / %7.4f%%  (bound 1%% / 3%%)\n"
                    "  convolution of 128x64    %7.3f%% / %7.3f%%  (finding)\n"
                    "  SH9                      %7.1f%% / %7.1f%%  (finding)\n"
                    "  seed 8x8 + 2x2 box       %7.1f%% / %7.1f%%  (finding)\n",
                    environment.name.c_str(), 100 * convolution.mean, 100 * convolution.max, 100 * coarseError.mean,
                    100 * coarseError.max, 100 * sh9.mean, 100 * sh9.max, 100 * seedError.mean, 100 * seedError.max);
        EXPECT_LT(convolution.mean, 0.01) << environment.name;
        EXPECT_LT(convolution.max, 0.03) << environment.name << " worst texel (" << convolution.worstX << ", "
                                         << convolution.worstY << ")";
    }
}

TEST(DiffuseMap, BakedDiffuseMatchesIntegralOver1024x512Probes) {
    // The original probes live beside the repository (../shared), not in a user's clone.
    const std::string directory = GLINT_SOURCE_DIR "/../shared/data/probes/";
    if (!std::filesystem::exists(directory + "studio_small_03_1k.hdr")) GTEST_SKIP() << "no " << directory;
    for (const char* file : {"studio_small_03_1k.hdr", "st_fagans_interior_1k.hdr", "venice_sunset_1k.exr"}) {
        Result<RadianceImage> probe = loadEnvironmentImage(directory + file);
        ASSERT_TRUE(probe.ok()) << probe.error();
        RadianceImage expected(kDiffuseWidth, kDiffuseHeight);
        reference::diffuse(probe.value().view(), expected.view());
        const EnvironmentMaps maps = bakeEnvironment(probe.value().view(), BakeSettings{}, Orientation());
        const reference::RelativeError error = reference::relativeError(maps.diffuse.view(), expected.view());
        std::printf("%s: baked 64x32 diffuse (convolution of a 256x128 copy) vs brute force over 1024x512: "
                    "mean %.3f%% (bound 1%%), max %.3f%% (bound 3%%)\n", file, 100 * error.mean, 100 * error.max);
        EXPECT_LT(error.mean, 0.01) << file;
        EXPECT_LT(error.max, 0.03) << file;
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
    std::printf("constant environment: convolution max relative error %.3g, SH9 %.3g (bound 0.005)\n", error.max, sh9Error.max);
    EXPECT_LT(error.max, 0.005);
    EXPECT_LT(sh9Error.max, 0.005);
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
