#include "camera/hdr_merge.h"

#include "camera_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace glint {
namespace {

using camera::Exposure;
using camera::InverseResponse;
using camera::MergeSettings;
using camera::RadianceScale;

// A radiance ramp over four decades, log-spaced along x, with a different tint per row band so the channels
// differ: the scene the merge must recover.
RadianceImage radianceRamp(int width, int height, double low, double high) {
    RadianceImage scene(width, height);
    for (int y = 0; y < height; ++y) {
        const glm::vec3 tint = y < height / 3 ? glm::vec3(1.0f, 0.8f, 0.6f) : y < 2 * height / 3 ? glm::vec3(0.7f, 1.0f, 0.9f) : glm::vec3(1.0f);
        for (int x = 0; x < width; ++x) {
            const double t = (x + 0.5) / width;
            scene.at(x, y) = tint * static_cast<float>(low * std::pow(high / low, t));
        }
    }
    return scene;
}

struct Bracket {
    std::vector<Rgba8Image> frames;
    std::vector<double> seconds;
    std::vector<Exposure> exposures() const {
        std::vector<Exposure> list;
        for (std::size_t i = 0; i < frames.size(); ++i) list.push_back({frames[i].view(), seconds[i]});
        return list;
    }
};

Bracket simulate(const RadianceImage& scene, const std::vector<double>& seconds, const testing::SensorModel& sensor, unsigned seed) {
    std::mt19937 random(seed);
    Bracket bracket;
    bracket.seconds = seconds;
    for (double t : seconds) bracket.frames.push_back(testing::expose(scene.view(), t, sensor, random));
    return bracket;
}

TEST(HdrMerge, RecoversRadianceRampWithinQuantisationBoundWithoutNoise) {
    // Short 1/16 s and long 1 s (the seed's front pair): the long exposure clips at radiance 1, the short at 16.
    const RadianceImage scene = radianceRamp(400, 30, 0.01, 12.0);
    const testing::SensorModel sensor;  // sRGB, no noise
    const Bracket bracket = simulate(scene, {1.0 / 16.0, 1.0}, sensor, 1);
    RadianceImage merged(scene.width(), scene.height());
    const auto exposures = bracket.exposures();
    Result<camera::MergeStats> stats = camera::mergeExposures(exposures, InverseResponse::srgb(), {}, merged.view());
    ASSERT_TRUE(stats.ok()) << stats.error();

    // Per pixel the bound is the widest quantisation interval among the exposures it was merged from: the merge
    // is a weighted mean of per-exposure estimates, each inside its interval [f^-1(Z - 1/2), f^-1(Z + 1/2)] / t.
    double worstRatio = 0.0, worstRelative = 0.0;
    int checked = 0;
    for (int y = 0; y < scene.height(); ++y) {
        for (int x = 0; x < scene.width(); ++x) {
            for (int c = 0; c < 3; ++c) {
                double bound = 0.0;
                bool used = false;
                for (std::size_t i = 0; i < bracket.frames.size(); ++i) {
                    const Rgba8 pixel = bracket.frames[i].at(x, y);
                    const int code = c == 0 ? pixel.r : c == 1 ? pixel.g : pixel.b;
                    if (i > 0 && std::max({pixel.r, pixel.g, pixel.b}) >= 250) continue;
                    if (code == 0 || code == 255) continue;
                    used = true;
                    const double width = testing::srgbDecode((code + 0.5) / 255.0) - testing::srgbDecode((code - 0.5) / 255.0);
                    bound = std::max(bound, width / bracket.seconds[i]);
                }
                if (!used) continue;
                const double truth = scene.at(x, y)[c];
                const double error = std::abs(static_cast<double>(merged.at(x, y)[c]) - truth);
                worstRatio = std::max(worstRatio, error / bound);
                worstRelative = std::max(worstRelative, error / truth);
                ++checked;
            }
        }
    }
    std::printf("noise-free ramp 0.01..12 (%d samples): largest error / per-pixel quantisation bound = %.3f (bound 1), "
                "largest relative error %.3f%%\n", checked, worstRatio, 100.0 * worstRelative);
    EXPECT_GT(checked, scene.width() * scene.height() * 3 * 9 / 10);
    EXPECT_LE(worstRatio, 1.0 + 1e-4);
}

TEST(HdrMerge, RecoversRadianceRampFromNoisyClippedExposures) {
    // Read noise 1/1000 of full scale, shot noise of a 20k-electron well, clipping and 8-bit quantisation.
    const RadianceImage scene = radianceRamp(600, 300, 0.02, 12.0);
    testing::SensorModel sensor;
    sensor.readNoise = 0.001;
    sensor.fullWellElectrons = 20000.0;
    const Bracket bracket = simulate(scene, {1.0 / 16.0, 1.0}, sensor, 7);
    RadianceImage merged(scene.width(), scene.height());
    const auto exposures = bracket.exposures();
    Result<camera::MergeStats> stats = camera::mergeExposures(exposures, InverseResponse::srgb(), {}, merged.view());
    ASSERT_TRUE(stats.ok()) << stats.error();

    // Per column (one true radiance per tint band) compare the mean of the merged pixels with the truth (bias) and
    // the pixels' spread with the noise the sensor model predicts for the exposure that dominates (noise bound).
    double worstBias = 0.0, worstSpreadRatio = 0.0;
    for (int x = 0; x < scene.width(); ++x) {
        for (int band = 0; band < 3; ++band) {
            const int y0 = band * scene.height() / 3, y1 = (band + 1) * scene.height() / 3;
            for (int c = 0; c < 3; ++c) {
                const double truth = scene.at(x, y0)[c];
                double sum = 0.0, sumSquares = 0.0;
                for (int y = y0; y < y1; ++y) {
                    const double value = merged.at(x, y)[c];
                    sum += value;
                    sumSquares += (value - truth) * (value - truth);
                }
                const double n = y1 - y0;
                const double bias = std::abs(sum / n - truth) / truth;
                const double rms = std::sqrt(sumSquares / n) / truth;
                // The merge is no worse than the noisier of the two estimates the hat weights can pick from; the
                // quantisation step of the exposure used adds a uniform error of step / sqrt(12).
                double predicted = 0.0;
                for (double t : bracket.seconds) {
                    const double signal = truth * t;
                    if (signal >= 0.98) continue;  // clipped there
                    const double noise = std::sqrt(sensor.readNoise * sensor.readNoise + signal / sensor.fullWellElectrons);
                    const double encoded = testing::srgbEncode(signal);
                    const double step = testing::srgbDecode(std::min(1.0, encoded + 1.0 / 255.0)) - testing::srgbDecode(encoded);
                    predicted = std::max(predicted, std::sqrt(noise * noise + step * step / 12.0) / signal);
                }
                // The column mean's own noise is predicted / sqrt(n): the bias is judged in those units.
                if (predicted > 0.0) worstBias = std::max(worstBias, bias / (predicted / std::sqrt(n)));
                if (predicted > 0.0) worstSpreadRatio = std::max(worstSpreadRatio, rms / predicted);
            }
        }
    }
    // 5400 column means of 100 pixels: a z-score of 5 is out of reach of chance; the rms of 100 samples is itself
    // uncertain by about 7%, so 1.3 leaves room for that and for the rejection threshold's selection.
    std::printf("noisy ramp 0.02..12: largest |column mean - truth| = %.2f standard errors (bound 5), largest rms / predicted "
                "noise %.2f (bound 1.3)\n", worstBias, worstSpreadRatio);
    EXPECT_LT(worstBias, 5.0);
    EXPECT_LT(worstSpreadRatio, 1.3);
}

TEST(HdrMerge, RejectsOverExposedPixelsOfTheLongerExposure) {
    // Left half dim, right half a lamp that clips the long exposure (1 s) but not the short one (1/16 s), and a
    // last column that clips both.
    RadianceImage scene(64, 8, glm::vec3(0.2f, 0.3f, 0.25f));
    for (int y = 0; y < 8; ++y) {
        for (int x = 32; x < 63; ++x) scene.at(x, y) = {6.0f, 2.0f, 0.5f};
        scene.at(63, y) = {40.0f, 40.0f, 40.0f};
    }
    const Bracket bracket = simulate(scene, {1.0 / 16.0, 1.0}, testing::SensorModel{}, 3);
    RadianceImage merged(scene.width(), scene.height());
    const auto exposures = bracket.exposures();
    const MergeSettings settings;
    Result<camera::MergeStats> stats = camera::mergeExposures(exposures, InverseResponse::srgb(), settings, merged.view());
    ASSERT_TRUE(stats.ok()) << stats.error();

    std::size_t expectedRejected = 0, expectedClippedInAll = 0;
    double worstLamp = 0.0;
    const InverseResponse srgb = InverseResponse::srgb();
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 64; ++x) {
            const Rgba8 longPixel = bracket.frames[1].at(x, y);
            const Rgba8 shortPixel = bracket.frames[0].at(x, y);
            if (std::max({longPixel.r, longPixel.g, longPixel.b}) >= settings.clipCode) ++expectedRejected;
            if (std::max({shortPixel.r, shortPixel.g, shortPixel.b}) >= settings.clipCode) ++expectedClippedInAll;
            if (x >= 32 && x < 63) {
                // Rejected long exposure: the value is the short exposure's own estimate.
                const glm::vec3 fromShort(srgb.linear(0, shortPixel.r) * 16.0f, srgb.linear(1, shortPixel.g) * 16.0f,
                                          srgb.linear(2, shortPixel.b) * 16.0f);
                for (int c = 0; c < 3; ++c) {
                    worstLamp = std::max(worstLamp, std::abs(static_cast<double>(merged.at(x, y)[c] - fromShort[c])) / fromShort[c]);
                }
            }
        }
    }
    std::printf("rejected %zu long-exposure pixels (expected %zu), clipped in all %zu (expected %zu); lamp pixels vs the "
                "short exposure alone: largest relative difference %.2g (bound 1e-6); lamp red %.3f vs true 6\n",
                stats.value().rejectedOverExposed, expectedRejected, stats.value().overExposedInAll, expectedClippedInAll,
                worstLamp, static_cast<double>(merged.at(40, 4).x));
    EXPECT_EQ(stats.value().rejectedOverExposed, expectedRejected);
    EXPECT_EQ(stats.value().overExposedInAll, expectedClippedInAll);
    EXPECT_GT(expectedRejected, 0u);
    EXPECT_LT(worstLamp, 1e-6);
    EXPECT_NEAR(merged.at(40, 4).x, 6.0f, 6.0f * 0.02f);
    // Clipped in both: the short exposure's reading, a lower bound (1 / (1/16) = 16 < 40).
    EXPECT_NEAR(merged.at(63, 4).x, 16.0f, 1e-3f);
}

TEST(HdrMerge, SingleExposureIsLineariseDividedByTime) {
    const RadianceImage scene = radianceRamp(50, 3, 0.01, 0.9);
    const Bracket bracket = simulate(scene, {0.5}, testing::SensorModel{}, 2);
    RadianceImage merged(50, 3), linear(50, 3);
    const auto exposures = bracket.exposures();
    ASSERT_TRUE(camera::mergeExposures(exposures, InverseResponse::srgb(), {}, merged.view()).ok());
    camera::linearise(bracket.frames[0].view(), InverseResponse::srgb(), linear.view());
    for (int x = 0; x < 50; ++x) EXPECT_FLOAT_EQ(merged.at(x, 1).y, linear.at(x, 1).y / 0.5f);
}

TEST(HdrMerge, BadInputsAreErrorsNotCrashes) {
    Rgba8Image frame(8, 8), other(4, 4);
    RadianceImage out(8, 8);
    const InverseResponse srgb = InverseResponse::srgb();
    EXPECT_FALSE(camera::mergeExposures({}, srgb, {}, out.view()).ok());
    const Exposure nanTime[] = {{frame.view(), std::nan("")}};
    EXPECT_FALSE(camera::mergeExposures(nanTime, srgb, {}, out.view()).ok());
    const Exposure infTime[] = {{frame.view(), INFINITY}};
    EXPECT_FALSE(camera::mergeExposures(infTime, srgb, {}, out.view()).ok());
    const Exposure mismatched[] = {{frame.view(), 1.0}, {other.view(), 0.5}};
    Result<camera::MergeStats> result = camera::mergeExposures(mismatched, srgb, {}, out.view());
    ASSERT_FALSE(result.ok());
    std::printf("size mismatch reads: %s\n", result.error().c_str());
    EXPECT_NE(result.error().find("exposure 1"), std::string::npos);
}

TEST(RadianceScale, BrightestWellExposedBecomesOneAndHighlightsReachTheCeiling) {
    const MergeSettings merge;
    const RadianceScale scale;  // 1.0 and 1.5
    const float brightest = camera::brightestWellExposed(0.25, InverseResponse::srgb(), merge);
    const float expected = static_cast<float>(testing::srgbDecode((merge.clipCode - 1) / 255.0) / 0.25);
    EXPECT_NEAR(brightest, expected, expected * 1e-6f);
    EXPECT_FLOAT_EQ(camera::scaleValue(brightest, brightest, scale), 1.0f);
    EXPECT_FLOAT_EQ(camera::scaleValue(0.5f * brightest, brightest, scale), 0.5f);
    // C1 at the white point, monotone, and bounded by the ceiling.
    const float epsilon = 1e-3f;
    const float slope = (camera::scaleValue(brightest * (1 + epsilon), brightest, scale) - 1.0f) / epsilon;
    float previous = 0.0f, largest = 0.0f;
    for (float factor = 0.0f; factor < 1000.0f; factor = factor * 1.05f + 0.01f) {
        const float value = camera::scaleValue(factor * brightest, brightest, scale);
        EXPECT_GE(value, previous);
        previous = value;
        largest = value;
    }
    std::printf("scale: slope just above white %.4f (1), value at 1000x white %.5f (ceiling 1.5)\n", static_cast<double>(slope),
                static_cast<double>(largest));
    EXPECT_NEAR(slope, 1.0f, 2e-3f);
    EXPECT_LE(largest, scale.ceiling);
    EXPECT_GT(largest, scale.ceiling - 1e-3f);
    RadianceScale clip = scale;
    clip.highlights = RadianceScale::Highlights::Clip;
    EXPECT_FLOAT_EQ(camera::scaleValue(3.0f * brightest, brightest, clip), 1.5f);
    RadianceScale keep = scale;
    keep.highlights = RadianceScale::Highlights::Keep;
    EXPECT_FLOAT_EQ(camera::scaleValue(3.0f * brightest, brightest, keep), 3.0f);
}

}  // namespace
}  // namespace glint
