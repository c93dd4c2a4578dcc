#include "capture/camera_environment.h"
#include "capture/virtual_rig.h"
#include "lighting/environment_image.h"
#include "camera/stitch.h"
#include "lighting/equirect.h"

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
