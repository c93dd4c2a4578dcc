// The baked maps of environments with a small, very bright sun against a float64 brute-force sum over every
// texel of the full-resolution source (docs/lighting.md, "Bright texels"), and what holds for a camera map,
// whose radiance is clipped.
#include "lighting/environment_baker.h"
#include "lighting/environment_image.h"
#include "lighting/equirect.h"
#include "lighting/src/zonal_filter.h"
#include "lighting_reference.h"
#include "reached_error.h"
#include "sun_environment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace glint {
namespace {

constexpr int kSourceWidth = 1024, kSourceHeight = 512;  // the real probes' size; the baker filters a 256x128 copy
constexpr int kLevels = 5;

struct Kernel {
    bool ggx = false;
    double alphaSquared = 0.0;

    // The brute-force weight of source direction l for output direction n: max(0, n.l) / pi, or GGX D(h) max(0, n.l)
    // with h = normalize(n + l) (lighting_reference.h).
    double weight(const glm::dvec3& n, const glm::dvec3& l) const {
        const double cosine = glm::dot(n, l);
        if (cosine <= 0.0) return 0.0;
        if (!ggx) return cosine / reference::kPi;
        const double nh = glm::dot(n, glm::normalize(n + l));
        const double denominator = nh * nh * (alphaSquared - 1.0) + 1.0;
        return alphaSquared / (reference::kPi * denominator * denominator) * cosine;
    }
};

Kernel kernelForLevel(int level) {
    if (level == 0) return {};
    const double roughness = static_cast<double>(level) / (kLevels - 1);
    return {true, roughness * roughness * roughness * roughness};
}

// The brute-force sums over every texel of the full-resolution sky for every output texel of one map: the
// numerator sum L w dOmega and the weight sum w dOmega. The sky depends on the elevation only and the output's
// columns fall every (source width / output width) source columns, so every column of an output row has the same
// sums: they are summed for column 0 and checked against column 1.
struct SkySums {
    int width = 0, height = 0;
    std::vector<glm::dvec3> numerator;  // per output row
    std::vector<double> weight;
};

SkySums skySums(const reference::Texels& sky, const Kernel& kernel, int width, int height) {
    SkySums sums{width, height, std::vector<glm::dvec3>(static_cast<std::size_t>(height)), std::vector<double>(static_cast<std::size_t>(height))};
    const auto sumAt = [&](int x, int y, glm::dvec3& numerator, double& weight) {
        const glm::dvec3 n = reference::texelDirection(x, y, width, height);
        numerator = glm::dvec3(0.0), weight = 0.0;
        for (std::size_t i = 0; i < sky.directions.size(); ++i) {
            const double w = kernel.weight(n, sky.directions[i]) * sky.solidAngles[i];
            numerator += sky.radiance[i] * w;
            weight += w;
        }
    };
    for (int y = 0; y < height; ++y) {
        sumAt(0, y, sums.numerator[static_cast<std::size_t>(y)], sums.weight[static_cast<std::size_t>(y)]);
    }
    glm::dvec3 numerator;
    double weight;
    const int row = height / 3;
    sumAt(1, row, numerator, weight);
    EXPECT_NEAR(numerator.g, sums.numerator[static_cast<std::size_t>(row)].g, 1e-12 * std::abs(numerator.g) + 1e-300)
        << "the sky's sums are not the same in every column";
    return sums;
}

// The brute-force map of sky + sun: the sky's sums plus, over the texels where the sun's map differs from the
// sky's, the difference of radiance times the weight: the sum over every texel of the sun's map, regrouped.
RadianceImage bruteForce(const SkySums& sky, const Kernel& kernel, RadianceView skyMap, RadianceView sunMap) {
    struct Changed {
        glm::dvec3 direction, radianceTimesSolidAngle;
    };
    std::vector<Changed> changed;
    for (int y = 0; y < sunMap.height(); ++y) {
        for (int x = 0; x < sunMap.width(); ++x) {
            if (sunMap.at(x, y) == skyMap.at(x, y)) continue;
            changed.push_back({reference::texelDirection(x, y, sunMap.width(), sunMap.height()),
                               (glm::dvec3(sunMap.at(x, y)) - glm::dvec3(skyMap.at(x, y))) *
                                   reference::texelSolidAngle(y, sunMap.width(), sunMap.height())});
        }
    }
    RadianceImage out(sky.width, sky.height);
    for (int y = 0; y < sky.height; ++y) {
        for (int x = 0; x < sky.width; ++x) {
            const glm::dvec3 n = reference::texelDirection(x, y, sky.width, sky.height);
            glm::dvec3 sum = sky.numerator[static_cast<std::size_t>(y)];
            for (const Changed& texel : changed) sum += texel.radianceTimesSolidAngle * kernel.weight(n, texel.direction);
            out.at(x, y) = glm::vec3(kernel.ggx ? sum / sky.weight[static_cast<std::size_t>(y)] : sum);
        }
    }
    return out;
}

float lowestValue(RadianceView map) {
    float lowest = map.at(0, 0).r;
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) lowest = std::min({lowest, map.at(x, y).r, map.at(x, y).g, map.at(x, y).b});
    }
    return lowest;
}

// What the bake reaches, the largest over the fifteen environments, per map (diffuse, then specular levels 1-4):
// mean and max relative error per texel. The largest max is the same with every sun: it is the sky's own, where
// the 256x128 copy moves the horizon's edge between the sky and the ground (level 1, row 33). Before the bright
// texels were taken out: up to 1.5% / 56% (diffuse) and 2.2% / 52% (level 4). The design's ceiling is 1% mean
// and 3% max for the diffuse map, 1% / 5% for the specular chain.
struct Reached {
    double mean, max;
};
constexpr Reached kReached[kLevels] = {
    {9.8e-5, 4.2e-4}, {3.5e-4, 2.64e-3}, {1.3e-4, 3.2e-4}, {9.7e-5, 2.6e-4}, {1.01e-4, 4.2e-4},
};
constexpr double kCeilingMean = 0.01, kCeilingMax[kLevels] = {0.03, 0.05, 0.05, 0.05, 0.05};

// Every texel of the baked diffuse map (64x32) and of specular levels 1-4 against the brute-force sum over the
// 1024x512 source, for a 0.5-degree sun carrying 50, 80 and 95% of the energy at 2, 5, 10, 45 and 90 degrees.
// No map may go below zero, nor ring: every texel is held by the max bound, the sun's surroundings included.
TEST(SunInProbe, BakedMapsMatchTheBruteForceSumOverTheFullResolutionSource) {
    const RadianceImage sky = testing::makeSky(kSourceWidth, kSourceHeight);
    const reference::Texels skyTexels = reference::texelsOf(sky.view());
    const BakeSettings settings;
    std::vector<SkySums> sums;
    for (int k = 0; k < kLevels; ++k) {
        const int width = k == 0 ? settings.diffuseWidth : settings.reflectionWidth >> k;
        sums.push_back(skySums(skyTexels, kernelForLevel(k), width, width / 2));
    }
    Reached worst[kLevels] = {};
    std::printf("baked maps vs brute force over the 1024x512 source, mean / max relative error per texel:\n"
                "%-18s | %-19s | %-19s | %-19s | %-19s | %-19s\n",
                "environment", "diffuse 64x32", "level 1 (r 0.25)", "level 2 (r 0.5)", "level 3 (r 0.75)", "level 4 (r 1)");
    for (double fraction : {0.5, 0.8, 0.95}) {
        for (double elevation : {2.0, 5.0, 10.0, 45.0, 90.0}) {
            const testing::SunSky sun{elevation, fraction};
            const RadianceImage map = testing::makeSunSky(sun, kSourceWidth, kSourceHeight);
            const EnvironmentMaps maps = bakeEnvironment(map.view(), settings, Orientation());
            std::string line = testing::describe(sun);
            line.resize(18, ' ');
            for (int k = 0; k < kLevels; ++k) {
                const RadianceImage& baked = k == 0 ? maps.diffuse : maps.specular[static_cast<std::size_t>(k)];
                const RadianceImage expected = bruteForce(sums[static_cast<std::size_t>(k)], kernelForLevel(k), sky.view(), map.view());
                const reference::RelativeError error = reference::relativeError(baked.view(), expected.view());
                char cell[32];
                std::snprintf(cell, sizeof cell, " | %7.4f%% / %7.4f%%", 100 * error.mean, 100 * error.max);
                line += cell;
                worst[k].mean = std::max(worst[k].mean, error.mean);
                worst[k].max = std::max(worst[k].max, error.max);
                const double meanBound = std::min(test::boundForReached(kReached[k].mean), kCeilingMean);
                const double maxBound = std::min(test::boundForReached(kReached[k].max), kCeilingMax[k]);
                EXPECT_LT(error.mean, meanBound) << testing::describe(sun) << " map " << k;
                EXPECT_LT(error.max, maxBound) << testing::describe(sun) << " map " << k << " worst texel (" << error.worstX
                                               << ", " << error.worstY << ")";
                EXPECT_GE(lowestValue(baked.view()), 0.0f) << testing::describe(sun) << " map " << k;
            }
            std::printf("%s\n", line.c_str());
        }
    }
    for (int k = 0; k < kLevels; ++k) {
        std::printf("map %d: largest mean %.2g (bound %.2g), largest max %.2g (bound %.2g)\n", k, worst[k].mean,
                    std::min(test::boundForReached(kReached[k].mean), kCeilingMean), worst[k].max,
                    std::min(test::boundForReached(kReached[k].max), kCeilingMax[k]));
    }
}

// Where the error came from before the bright texels were taken out, for the worst environments: the brute-force
// sum over the baker's 256x128 copy (what the filters used to see) against the sum over the 1024x512 source, and
// the zonal filter of that copy against the brute-force sum over the same copy. The copy is most of it: a
// 1024x512 texel moves by up to 0.7 degrees to the centre of its 256x128 texel, which at a normal whose horizon
// passes near the sun adds or removes a large share of a small irradiance (the worst texels face the ground).
// The filter's own error (dropped harmonics, 1e-7 of a row's weight, against a texel 1e4 times the mean) is the
// smaller part. The test holds both findings.
TEST(SunInProbe, TheCoarseCopyPutsTheSunOnTheWrongSideOfTheHorizon) {
    const RadianceImage sky = testing::makeSky(kSourceWidth, kSourceHeight);
    const SkySums sums = skySums(reference::texelsOf(sky.view()), Kernel{}, 64, 32);
    for (double elevation : {2.0, 10.0}) {
        const testing::SunSky sun{elevation, 0.95};
        const RadianceImage map = testing::makeSunSky(sun, kSourceWidth, kSourceHeight);
        const RadianceImage expected = bruteForce(sums, Kernel{}, sky.view(), map.view());
        RadianceImage copy(256, 128);
        equirect::resample(map.view(), copy.view());
        RadianceImage overCopy(64, 32);
        reference::diffuse(copy.view(), overCopy.view());
        EquirectSpectrum spectrum;
        computeSpectrum(copy.view(), spectrum);
        RadianceImage filtered(64, 32);
        applyZonalFilter(spectrum, ZonalKernel::clampedCosine(), filtered.view());
        const reference::RelativeError copyError = reference::relativeError(overCopy.view(), expected.view());
        const reference::RelativeError filterError = reference::relativeError(filtered.view(), overCopy.view());
        const glm::dvec3 worstNormal = reference::texelDirection(copyError.worstX, copyError.worstY, 64, 32);
        std::printf("%s, 64x32 diffuse, mean / max relative error per texel:\n"
                    "  brute force over the 256x128 copy vs over the 1024x512 source  %7.3f%% / %7.3f%% "
                    "(worst texel (%d, %d), normal %.1f degrees from the sun)\n"
                    "  zonal filter of the copy without lights vs brute force over it %7.4f%% / %7.4f%%\n",
                    testing::describe(sun).c_str(), 100 * copyError.mean, 100 * copyError.max, copyError.worstX,
                    copyError.worstY,
                    std::acos(glm::dot(worstNormal, testing::sunDirection(sun))) * 180.0 / reference::kPi,
                    100 * filterError.mean, 100 * filterError.max);
        EXPECT_GT(copyError.max, kCeilingMax[0]) << testing::describe(sun);
        EXPECT_LT(filterError.max, 0.1 * copyError.max) << testing::describe(sun);
    }
}

// The real 1024x512 probes (beside the repository in ../shared/data/probes/), every map of the bake against the
// brute-force sum over all their texels. Too slow for every run (524288 source texels for each of the 12928 output
// texels: about four minutes a probe on the loaded 2-core development VM), so it is run by name for
// docs/lighting.md:
//   build/tests/lighting/lighting_tests --gtest_also_run_disabled_tests --gtest_filter='SunInProbe.DISABLED_*'
// The diffuse map is held by DiffuseMap.BakedMapMatchesTheIntegralOverA1024x512Source.
TEST(SunInProbe, DISABLED_RealProbesAgainstTheBruteForceSumOverTheFullResolutionSource) {
    const std::string directory = GLINT_SOURCE_DIR "/../shared/data/probes/";
    std::printf("%-26s | %-19s | %-19s | %-19s | %-19s | %-19s\n", "probe", "diffuse 64x32", "level 1 (r 0.25)",
                "level 2 (r 0.5)", "level 3 (r 0.75)", "level 4 (r 1)");
    for (const char* file : {"studio_small_03_1k.hdr", "st_fagans_interior_1k.hdr", "venice_sunset_1k.exr"}) {
        if (!std::filesystem::exists(directory + file)) continue;
        Result<RadianceImage> probe = loadEnvironmentImage(directory + file);
        ASSERT_TRUE(probe.ok()) << probe.error();
        const EnvironmentMaps maps = bakeEnvironment(probe.value().view(), BakeSettings{}, Orientation());
        std::string line = file;
        line.resize(26, ' ');
        for (int k = 0; k < kLevels; ++k) {
            const RadianceImage& baked = k == 0 ? maps.diffuse : maps.specular[static_cast<std::size_t>(k)];
            RadianceImage expected(baked.width(), baked.height());
            if (k == 0) {
                reference::diffuse(probe.value().view(), expected.view());
            } else {
                reference::ggx(probe.value().view(), static_cast<double>(k) / (kLevels - 1), expected.view());
            }
            const reference::RelativeError error = reference::relativeError(baked.view(), expected.view());
            char cell[32];
            std::snprintf(cell, sizeof cell, " | %7.4f%% / %7.4f%%", 100 * error.mean, 100 * error.max);
            line += cell;
        }
        std::printf("%s\n", line.c_str());
    }
}

}  // namespace
}  // namespace glint
