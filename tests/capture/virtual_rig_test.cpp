#include "capture/camera_environment.h"
#include "capture/src/virtual_rig.h"
#include "camera/camera_pipeline.h"
#include "camera/frame_decode.h"
#include "camera/hdr_merge.h"
#include "lighting/environment_image.h"
#include "camera/stitch.h"
#include "lighting/equirect.h"
#include "scene/environment_source.h"

#include "capture_test_support.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace glint {
namespace {

// Noise off (noise is the merge tests' subject): inside a camera's field of view, away from its border and from
// the blend band, the stitched map must be
// the probe as the merge and the radiance scale define it: scaleValue(probe(R^-1 d), brightest).
TEST(VirtualRig, PipelineRecoversTheProbeInsideTheCamerasView) {
    for (const char* path : {"still", "turn"}) {
        const std::string spec = "virtual:" + testing::probe() + "?size=160x120&map=256&path=" + path + "&time=2&highlights=keep&noise=0&well=0";
        Result<std::unique_ptr<capture::CameraEnvironmentSource>> source = capture::openCameraEnvironmentSource(spec);
        ASSERT_TRUE(source.ok()) << source.error();
        Result<EnvironmentCapture> captured = source.value()->capture();
        ASSERT_TRUE(captured.ok()) << captured.error();
        Result<RadianceImage> probe = loadEnvironmentImage(testing::probe());
        ASSERT_TRUE(probe.ok());
        const float brightest = source.value()->lastStats().brightestWellExposed;
        const glm::mat3 toProbe = glm::mat3_cast(glm::inverse(captured.value().capturedAt.deviceToWorld()));
        const camera::RigDescription& rig = source.value()->rig().rig();
        const auto* virtualRig = dynamic_cast<const capture::VirtualRig*>(&source.value()->rig());
        ASSERT_NE(virtualRig, nullptr);
        // Radiance that clips even the shortest exposure is only a lower bound after the merge (hdr_merge.h).
        // The back camera has one exposure (the seed's rig), so it clips where the front's short exposure would not.
        const double frontShortest = virtualRig->exposureSeconds(camera::CameraFacing::Front).front();
        const double backShortest = virtualRig->exposureSeconds(camera::CameraFacing::Back).front();
        // Below 1% of full scale in the longest exposure (sRGB code < 25) the 8-bit step alone is > 4% of the value.
        const double longest = virtualRig->exposureSeconds(camera::CameraFacing::Front).back();
        int dark = 0;
        std::vector<double> opticsErrors;
        const RadianceImage frontTruth = virtualRig->trueRadiance(camera::CameraFacing::Front, captured.value().capturedAt);
        const RadianceImage backTruth = virtualRig->trueRadiance(camera::CameraFacing::Back, captured.value().capturedAt);
        int clipped = 0;
        double sum = 0.0, sumTruth = 0.0;
        int texels = 0;
        const RadianceImage& map = captured.value().equirect;
        for (int y = 0; y < map.height(); ++y) {
            for (int x = 0; x < map.width(); ++x) {
                const glm::vec3 d = equirect::directionFromUv({(float(x) + 0.5f) / float(map.width()), (float(y) + 0.5f) / float(map.height())});
                const camera::CameraModel& model = d.z > 0.0f ? rig.front : *rig.back;
                glm::vec2 pixel;
                if (std::abs(d.z) < 0.2f || !model.project(d, pixel) || pixel.x < 8 || pixel.y < 8 ||
                    pixel.x > float(model.width() - 8) || pixel.y > float(model.height() - 8)) {
                    continue;
                }
                // The truth a camera pixel holds (the probe through the pixel's footprint, VirtualRig::trueRadiance),
                // read at the pixel the texel projects to; the probe itself is the check of the optics below.
                const RadianceImage& pixels = d.z > 0.0f ? frontTruth : backTruth;
                const glm::vec3 truth = camera::samplePixel(pixels.view(), pixel.x, pixel.y);
                const glm::vec3 probeTruth = equirect::sampleBilinear(probe.value().view(), toProbe * d);
                opticsErrors.push_back(glm::length(glm::dvec3(truth - probeTruth)) / std::max(1e-9, double(glm::length(probeTruth))));
                if (std::max({truth.x, truth.y, truth.z}) * (d.z > 0.0f ? frontShortest : backShortest) > 0.8) {
                    ++clipped;
                    continue;
                }
                if (std::max({truth.x, truth.y, truth.z}) * longest < 0.01) {
                    ++dark;
                    continue;
                }
                // Keep: the scale is linear; only the well-exposed white is normalised to 1.
                const glm::vec3 expected = truth * (1.0f / brightest);
                sum += glm::length(glm::dvec3(map.at(x, y) - expected));
                sumTruth += glm::length(glm::dvec3(expected));
                ++texels;
            }
        }
        const double relative = sum / sumTruth;
        std::nth_element(opticsErrors.begin(), opticsErrors.begin() + static_cast<std::ptrdiff_t>(opticsErrors.size() / 2), opticsErrors.end());
        const double optics = opticsErrors.empty() ? 1.0 : opticsErrors[opticsErrors.size() / 2];
        std::printf("path %s, R0 yaw at t=2: %d texels inside the views (%d left out: clipped in every exposure, %d below 1%% of full scale): mean |stitched - scaled truth| / mean |scaled truth| = "
                    "%.2f%% (noise off; bound 2%%: 8-bit quantisation); rig pixels vs the probe sampled at the texel: median "
                    "relative difference %.2f%% (bound 5%%; the pixel footprint blurs the probe's edges and lamps)\n",
                    path, texels, clipped, dark, 100.0 * relative, 100.0 * optics);
        EXPECT_GT(texels, 1000);
        EXPECT_LT(relative, 0.02);
        EXPECT_LT(optics, 0.05);
    }
}

// The pipeline reads each camera on the grid its maps resolve (camera/stitch.h, samplingStride: every 5th pixel of
// the 640x480 front frame, every 4th of the back one, for 256x128 maps). The slow reference decodes, merges and
// stitches the whole frames. Without noise the two differ only where the frame holds detail finer than the grid
// (finer than half a map texel, which the map cannot hold anyway); with noise, each reads other noisy pixels, and
// both are compared with the noise-free truth through the full-resolution stitch.
TEST(VirtualRig, PipelineOnTheMapsGridMatchesTheFullResolutionReference) {
  for (const bool noise : {false, true}) {
    capture::VirtualRigSettings rigSettings;
    if (!noise) rigSettings.readNoise = 0.0, rigSettings.fullWellElectrons = 0.0;
    rigSettings.probePath = testing::probe();
    rigSettings.width = 640;
    rigSettings.height = 480;
    rigSettings.supersample = 1;
    Result<std::unique_ptr<capture::VirtualRig>> rig = capture::VirtualRig::open(rigSettings);
    ASSERT_TRUE(rig.ok()) << rig.error();
    const Result<camera::RigFrames> frames = rig.value()->grab();
    ASSERT_TRUE(frames.ok());
    camera::PipelineSettings settings;
    settings.rig = rig.value()->rig();
    Result<camera::CameraPipeline> pipeline = camera::CameraPipeline::build(settings);
    ASSERT_TRUE(pipeline.ok());
    RadianceImage equirect(256, 128), dualMap(256, 128);
    const Result<camera::PipelineStats> stats = pipeline.value().process(frames.value(), equirect.view(), dualMap.view());
    ASSERT_TRUE(stats.ok());
    const float brightest = stats.value().brightestWellExposed;

    // The reference: every pixel of every exposure, then the stitch at stride 1.
    const auto mergeWhole = [&](const std::vector<camera::RawFrame>& bracket, const camera::InverseResponse& response) {
        std::vector<Rgba8Image> codes;
        std::vector<camera::Exposure> exposures;
        for (const camera::RawFrame& frame : bracket) {
            codes.emplace_back(frame.width, frame.height);
            EXPECT_TRUE(camera::decodeFrame(frame, codes.back().view()).ok());
        }
        for (std::size_t i = 0; i < bracket.size(); ++i) exposures.push_back({codes[i].view(), bracket[i].exposureSeconds * bracket[i].analogueGain});
        RadianceImage radiance(bracket[0].width, bracket[0].height);
        EXPECT_TRUE(camera::mergeExposures(exposures, response, settings.merge, radiance.view()).ok());
        camera::scaleRadiance(std::span(radiance.data(), std::size_t{640} * 480), brightest, settings.scale);
        return radiance;
    };
    const auto truthOf = [&](camera::CameraFacing facing) {
        RadianceImage radiance = rig.value()->trueRadiance(facing, frames.value().capturedAt);
        camera::scaleRadiance(std::span(radiance.data(), std::size_t{640} * 480), brightest, settings.scale);
        return radiance;
    };
    camera::StitchSettings full;
    full.front = settings.rig.front;
    full.back = settings.rig.back;
    Result<camera::Stitcher> stitcher = camera::Stitcher::build(full);
    ASSERT_TRUE(stitcher.ok());
    const RadianceImage front = mergeWhole(frames.value().front, settings.frontResponse);
    const RadianceImage back = mergeWhole(frames.value().back, settings.backResponse);
    const RadianceImage frontTruth = truthOf(camera::CameraFacing::Front), backTruth = truthOf(camera::CameraFacing::Back);
    RadianceImage referenceEquirect(256, 128), referenceDual(256, 128), truthEquirect(256, 128), truthDual(256, 128);
    ASSERT_TRUE(stitcher.value().stitchEquirect(front.view(), back.view(), referenceEquirect.view()).ok());
    ASSERT_TRUE(stitcher.value().stitchDual(front.view(), back.view(), referenceDual.view()).ok());
    ASSERT_TRUE(stitcher.value().stitchEquirect(frontTruth.view(), backTruth.view(), truthEquirect.view()).ok());
    ASSERT_TRUE(stitcher.value().stitchDual(frontTruth.view(), backTruth.view(), truthDual.view()).ok());

    // Mean |a - b| over the texels relative to the mean |b|.
    const auto meanError = [](const RadianceImage& a, const RadianceImage& b) {
        double sum = 0.0, sumValue = 0.0;
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                sum += glm::length(glm::dvec3(a.at(x, y) - b.at(x, y)));
                sumValue += glm::length(glm::dvec3(b.at(x, y)));
            }
        }
        return sum / sumValue;
    };
    const double gridVsReference = meanError(equirect, referenceEquirect), dualGridVsReference = meanError(dualMap, referenceDual);
    const double gridVsTruth = meanError(equirect, truthEquirect), referenceVsTruth = meanError(referenceEquirect, truthEquirect);
    const double dualGridVsTruth = meanError(dualMap, truthDual), dualReferenceVsTruth = meanError(referenceDual, truthDual);
    std::printf("640x480 frames, noise %s, 256x128 maps, strides front %d back %d: grid vs full-resolution reference, mean |difference| "
                "%.2f%% (equirect) %.2f%% (dual); against the noise-free truth: grid %.2f%% / %.2f%%, reference %.2f%% / "
                "%.2f%% (bounds: without noise the difference below 2%%; the grid's error at most the reference's + 1%%)\n",
                noise ? "on" : "off", camera::samplingStride(settings.rig.front, 256, 128),
                camera::samplingStride(*settings.rig.back, 256, 128), 100.0 * gridVsReference, 100.0 * dualGridVsReference,
                100.0 * gridVsTruth, 100.0 * dualGridVsTruth, 100.0 * referenceVsTruth, 100.0 * dualReferenceVsTruth);
    EXPECT_GT(camera::samplingStride(settings.rig.front, 256, 128), 1);
    if (!noise) {
        EXPECT_LT(gridVsReference, 0.02);
        EXPECT_LT(dualGridVsReference, 0.02);
    }
    EXPECT_LT(gridVsTruth, referenceVsTruth + 0.01);
    EXPECT_LT(dualGridVsTruth, dualReferenceVsTruth + 0.01);
  }
}

// d_map = R0 R^-1 d (Orientation::lookupRotation): two maps captured at different orientations agree once each is
// read through its own R0, wherever both saw the same world direction.
TEST(VirtualRig, MapsCapturedAtDifferentOrientationsAgreeThroughLookupRotation) {
    const std::string spec = "virtual:" + testing::probe() + "?size=160x120&map=256&path=turn&rate=20&interval=0.5&noise=0&well=0";
    Result<std::unique_ptr<capture::CameraEnvironmentSource>> source = capture::openCameraEnvironmentSource(spec);
    ASSERT_TRUE(source.ok()) << source.error();
    Result<EnvironmentCapture> first = source.value()->capture();
    Result<EnvironmentCapture> second = source.value()->capture();  // 10 degrees of yaw later
    ASSERT_TRUE(first.ok() && second.ok());
    const Orientation now = Orientation::fromYawPitchRoll({5.0f, 0.0f, 0.0f});
    const glm::mat3 toFirst = now.lookupRotation(first.value().capturedAt);
    const glm::mat3 toSecond = now.lookupRotation(second.value().capturedAt);
    double sum = 0.0, sumValue = 0.0, sumWrong = 0.0;
    int count = 0;
    for (int i = 0; i < 200; ++i) {
        // Directions near the front camera's axis, where both captures see the scene (10 degrees apart).
        const float a = 0.3f * std::sin(float(i) * 1.7f), b = 0.2f * std::cos(float(i) * 2.3f);
        const glm::vec3 d = glm::normalize(glm::vec3(a, b, 1.0f));
        const glm::vec3 one = equirect::sampleBilinear(first.value().equirect.view(), toFirst * d);
        const glm::vec3 two = equirect::sampleBilinear(second.value().equirect.view(), toSecond * d);
        const glm::vec3 naive = equirect::sampleBilinear(second.value().equirect.view(), d);
        sum += glm::length(glm::dvec3(one - two));
        sumWrong += glm::length(glm::dvec3(one - naive));
        sumValue += glm::length(glm::dvec3(one));
        ++count;
    }
    std::printf("two captures 10 degrees apart read through lookupRotation: mean |difference| %.2f%% of the mean value "
                "(bound 5%%); without the rotation %.2f%%\n", 100.0 * sum / sumValue, 100.0 * sumWrong / sumValue);
    EXPECT_LT(sum / sumValue, 0.05);
    EXPECT_GT(sumWrong, 2.0 * sum);
}

TEST(VirtualRig, GrabsAreDeterministicAndBracketTheSeedWay) {
    Result<std::unique_ptr<capture::RigSource>> a = capture::openRigSource(testing::smallVirtual("seed=5"));
    Result<std::unique_ptr<capture::RigSource>> b = capture::openRigSource(testing::smallVirtual("seed=5"));
    ASSERT_TRUE(a.ok() && b.ok());
    Result<camera::RigFrames> fa = a.value()->grab(), fb = b.value()->grab();
    ASSERT_TRUE(fa.ok() && fb.ok());
    ASSERT_EQ(fa.value().front.size(), 2u);  // short + long
    ASSERT_EQ(fa.value().back.size(), 1u);   // one
    EXPECT_LT(fa.value().front[0].exposureSeconds, fa.value().front[1].exposureSeconds);
    EXPECT_NEAR(fa.value().front[1].exposureSeconds / fa.value().front[0].exposureSeconds, 16.0, 1e-9);
    EXPECT_EQ(fa.value().front[0].bytes, fb.value().front[0].bytes);
    EXPECT_EQ(fa.value().back[0].bytes, fb.value().back[0].bytes);
}

TEST(VirtualRig, BadSpecsAreErrorsThatSayWhy) {
    for (const std::string& spec : std::vector<std::string>{"virtual:", "virtual:" + testing::probe() + "?sise=10x10", "virtual:/no/such/probe.hdr",
                                   "virtual:" + testing::probe() + "?path=loop", "virtual:" + testing::probe() + "?fill=smear",
                                   "virtual:" + testing::probe() + "?bracket=99", "virtual:" + testing::probe() + "?size=10"}) {
        Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(spec);
        ASSERT_FALSE(source.ok()) << spec;
        std::printf("%s -> %s\n", spec.c_str(), source.error().c_str());
    }
}

}  // namespace
}  // namespace glint
