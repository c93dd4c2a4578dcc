// Lighting::submitCameraFrames: an application's own camera exposures become the shared environment through the
// same merge and stitch as Glint's camera sources, and bad frames leave the current maps in place.
#include <glint/Lighting.h>

#include "camera/camera_pipeline.h"
#include "capture/src/virtual_rig.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

// What an application would hand over: views of frames it owns. The virtual rig plays its cameras.
CameraFrames borrow(const camera::RigFrames& frames, double frontFov, double backFov) {
    CameraFrames out;
    const auto add = [](const camera::RawFrame& raw, std::vector<CameraExposure>& into) {
        CameraExposure exposure;
        exposure.format = static_cast<CameraPixelFormat>(raw.format);
        exposure.width = raw.width;
        exposure.height = raw.height;
        exposure.strideBytes = raw.strideBytes;
        exposure.bytes = raw.bytes.data();
        exposure.byteCount = raw.bytes.size();
        exposure.exposureSeconds = raw.exposureSeconds;
        exposure.analogueGain = raw.analogueGain;
        into.push_back(exposure);
    };
    for (const camera::RawFrame& raw : frames.front) add(raw, out.front);
    for (const camera::RawFrame& raw : frames.back) add(raw, out.back);
    out.frontFovDegrees = frontFov;
    out.backFovDegrees = backFov;
    out.capturedAt = frames.capturedAt;
    return out;
}

struct Rig {
    std::unique_ptr<capture::VirtualRig> source;
    camera::RigFrames frames;
};

Rig openRig(int width, int height) {
    capture::VirtualRigSettings settings;
    settings.probePath = test::sourcePath("assets/probes/studio_small_03_256.hdr");
    settings.width = width;
    settings.height = height;
    settings.supersample = 1;
    auto source = capture::VirtualRig::open(settings);
    EXPECT_TRUE(source) << (source ? "" : source.error());
    if (!source) return {};
    Rig rig{std::move(source).value(), {}};
    rig.frames = rig.source->grab().value();
    return rig;
}

std::unique_ptr<Lighting> smallLighting() {
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(64).build();
    EXPECT_TRUE(lighting) << (lighting ? "" : lighting.error());
    return lighting ? std::move(lighting).value() : nullptr;
}

TEST(CameraFrames, SubmittedExposuresBecomeTheMapsACameraSourceMakes) {
    Rig rig = openRig(160, 120);
    ASSERT_TRUE(rig.source);
    std::unique_ptr<Lighting> lighting = smallLighting();
    ASSERT_TRUE(lighting);
    const double frontFov = rig.source->rig().front.horizontalFovDegrees();
    const double backFov = rig.source->rig().back->horizontalFovDegrees();
    const Result<bool> submitted = lighting->submitCameraFrames(borrow(rig.frames, frontFov, backFov));
    ASSERT_TRUE(submitted) << submitted.error();

    // The reference: the same rig opened as a camera source, whose first capture takes the same frames, through
    // the pipeline and bake a live environment uses, at the same map size.
    Result<std::unique_ptr<Lighting>> source =
        Lighting::Builder()
            .source("virtual:" + test::sourcePath("assets/probes/studio_small_03_256.hdr") + "?size=160x120&supersample=1&map=64")
            .reflectionWidth(64)
            .live(false)
            .build();
    ASSERT_TRUE(source) << source.error();
    const std::shared_ptr<const EnvironmentMaps> expected = source.value()->maps();

    const std::shared_ptr<const EnvironmentMaps> maps = lighting->maps();
    ASSERT_EQ(maps->reflection().width(), 64);
    double largest = 0.0, sum = 0.0;
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 64; ++x) {
            const glm::vec3 a = maps->reflection().at(x, y), b = expected->reflection().at(x, y);
            largest = std::max(largest, static_cast<double>(glm::length(a - b)));
            sum += a.r + a.g + a.b;
        }
    }
    std::printf("reflection map: mean radiance %.3f, largest difference from the camera source's %.2g\n",
                sum / (3.0 * 64 * 32), largest);
    EXPECT_EQ(largest, 0.0);
    EXPECT_GT(sum, 0.0) << "the environment is black";

    // The exposures travel with the set, reduced, for inspectors: 2 front + 1 back, as the rig took them.
    ASSERT_EQ(maps->cameraInputs.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const Rgba8Image& input = maps->cameraInputs[i];
        EXPECT_EQ(input.width(), 160);
        EXPECT_EQ(input.height(), 120);
        const camera::RawFrame& raw = i < 2 ? rig.frames.front[i] : rig.frames.back[0];
        const std::size_t at = (static_cast<std::size_t>(60) * 160 + 80) * 3;  // RGB24, tightly packed
        EXPECT_EQ(input.at(80, 60).r, raw.bytes[at]) << "input " << i << " is not the camera's frame";
        EXPECT_EQ(input.at(80, 60).g, raw.bytes[at + 1]);
    }
}

TEST(CameraFrames, BadFramesAreErrorsNamingTheCameraAndKeepTheMaps) {
    Rig rig = openRig(160, 120);
    ASSERT_TRUE(rig.source);
    std::unique_ptr<Lighting> lighting = smallLighting();
    ASSERT_TRUE(lighting);
    const std::shared_ptr<const EnvironmentMaps> before = lighting->maps();

    const Result<bool> none = lighting->submitCameraFrames({});
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().find("no front camera"), std::string::npos) << none.error();

    CameraFrames shortFrame = borrow(rig.frames, 56, 75);
    shortFrame.front[1].byteCount /= 2;
    const Result<bool> cut = lighting->submitCameraFrames(shortFrame);
    ASSERT_FALSE(cut);
    EXPECT_NE(cut.error().find("front"), std::string::npos) << cut.error();

    CameraFrames noExposure = borrow(rig.frames, 56, 75);
    noExposure.back[0].exposureSeconds = 0.0;
    const Result<bool> dark = lighting->submitCameraFrames(noExposure);
    ASSERT_FALSE(dark);
    EXPECT_NE(dark.error().find("back"), std::string::npos) << dark.error();

    CameraFrames badFov = borrow(rig.frames, 0, 75);
    EXPECT_FALSE(lighting->submitCameraFrames(badFov));
    EXPECT_EQ(lighting->maps(), before) << "a refused submission replaced the maps";
}

TEST(CameraFrames, AnotherFrameSizeRebuildsThePipeline) {
    std::unique_ptr<Lighting> lighting = smallLighting();
    ASSERT_TRUE(lighting);
    for (const auto& [width, height] : {std::pair{160, 120}, std::pair{96, 72}, std::pair{160, 120}}) {
        Rig rig = openRig(width, height);
        ASSERT_TRUE(rig.source);
        const std::uint64_t before = lighting->maps()->generation;
        const Result<bool> submitted = lighting->submitCameraFrames(borrow(rig.frames, 56, 75));
        ASSERT_TRUE(submitted) << width << "x" << height << ": " << submitted.error();
        EXPECT_NE(lighting->maps()->generation, before);
    }
}

}  // namespace
}  // namespace glint
