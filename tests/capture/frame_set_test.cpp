#include "capture/camera_environment.h"
#include "capture/frame_set.h"
#include "scene/environment_source.h"

#include "capture_test_support.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace glint {
namespace {

TEST(FrameSet, RecordedSetReplaysTheLiveFramesExactly) {
    const std::string spec = testing::smallVirtual("path=sway&seed=3");
    Result<std::unique_ptr<capture::RigSource>> live = capture::openRigSource(spec);
    ASSERT_TRUE(live.ok()) << live.error();
    const std::string directory = test::outputPath("capture/recorded/x");
    std::filesystem::remove_all(std::filesystem::path(directory).parent_path());
    Result<int> written = capture::recordFrameSet(*live.value(), std::filesystem::path(directory).parent_path().string(), 3);
    ASSERT_TRUE(written.ok()) << written.error();

    Result<std::unique_ptr<capture::RigSource>> again = capture::openRigSource(spec);
    Result<std::unique_ptr<capture::RigSource>> replay =
        capture::openRigSource("frames:" + std::filesystem::path(directory).parent_path().string());
    ASSERT_TRUE(again.ok() && replay.ok()) << (replay.ok() ? "" : replay.error());
    EXPECT_EQ(replay.value()->rig().front.width(), 64);
    EXPECT_NEAR(replay.value()->rig().front.horizontalFovDegrees(), 56.0, 1e-9);
    for (int i = 0; i < 3; ++i) {
        Result<camera::RigFrames> a = again.value()->grab(), b = replay.value()->grab();
        ASSERT_TRUE(a.ok() && b.ok()) << (b.ok() ? "" : b.error());
        ASSERT_EQ(a.value().front.size(), b.value().front.size());
        for (std::size_t e = 0; e < a.value().front.size(); ++e) {
            EXPECT_DOUBLE_EQ(a.value().front[e].exposureSeconds, b.value().front[e].exposureSeconds);
            // Same pixels, in the same (RGB) order.
            EXPECT_EQ(a.value().front[e].format, b.value().front[e].format);
            EXPECT_EQ(a.value().front[e].bytes, b.value().front[e].bytes);
        }
        const glm::quat qa = a.value().capturedAt.deviceToWorld(), qb = b.value().capturedAt.deviceToWorld();
        EXPECT_NEAR(qa.w, qb.w, 1e-6f);
        EXPECT_NEAR(qa.y, qb.y, 1e-6f);
        EXPECT_DOUBLE_EQ(a.value().timestampSeconds, b.value().timestampSeconds);
    }
}

// The set shipped in assets/frames/ was recorded from the simulated rig named in its manifest; replaying it must
// give the environment that source gives now (same seed), up to PNG being lossless: exactly.
TEST(FrameSet, ShippedSetMatchesTheSourceItWasRecordedFrom) {
    const std::string directory = test::sourcePath("assets/frames/studio_sway");
    cv::FileStorage manifest(directory + "/manifest.yml", cv::FileStorage::READ);
    ASSERT_TRUE(manifest.isOpened()) << "assets/frames/studio_sway/manifest.yml is missing";
    std::string source;
    manifest["source"] >> source;
    // The manifest names the probe relative to the repository root.
    Result<std::unique_ptr<EnvironmentSource>> live = openEnvironmentSource(
        source.rfind("virtual:assets/", 0) == 0 ? "virtual:" + test::sourcePath(source.substr(8)) : source);
    Result<std::unique_ptr<EnvironmentSource>> replay = openEnvironmentSource("frames:" + directory);
    ASSERT_TRUE(live.ok()) << live.error();
    ASSERT_TRUE(replay.ok()) << replay.error();
    Result<EnvironmentCapture> a = live.value()->capture(), b = replay.value()->capture();
    ASSERT_TRUE(a.ok() && b.ok());
    double worst = 0.0;
    for (int y = 0; y < a.value().equirect.height(); ++y)
        for (int x = 0; x < a.value().equirect.width(); ++x)
            worst = std::max(worst, double(glm::length(a.value().equirect.at(x, y) - b.value().equirect.at(x, y))));
    std::printf("shipped set vs '%s': largest texel difference %.3g (bound 1e-6)\n", source.c_str(), worst);
    EXPECT_LT(worst, 1e-6);
}

TEST(FrameSet, MissingOrBrokenSetsAreErrors) {
    EXPECT_FALSE(openEnvironmentSource("frames:/no/such/dir").ok());
    const std::string directory = test::outputPath("capture/broken/manifest.yml");
    std::ofstream(directory) << "%YAML:1.0\n---\nglint_frames: 1\ncameras: []\n";
    Result<std::unique_ptr<EnvironmentSource>> broken = openEnvironmentSource("frames:" + std::filesystem::path(directory).parent_path().string());
    ASSERT_FALSE(broken.ok());
    std::printf("broken manifest: %s\n", broken.error().c_str());
}

}  // namespace
}  // namespace glint
