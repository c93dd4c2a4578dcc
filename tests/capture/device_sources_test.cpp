#include "capture/camera_environment.h"
#include "capture/src/libcamera_rig.h"
#include "scene/environment_source.h"

#include "capture_test_support.h"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>

namespace glint {
namespace {

TEST(DeviceSources, MissingV4l2DeviceIsAnErrorNamingTheDevice) {
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource("v4l2:/dev/video97");
    ASSERT_FALSE(source.ok());
    std::printf("v4l2 without a device: %s\n", source.error().c_str());
    EXPECT_NE(source.error().find("/dev/video97"), std::string::npos);
}

TEST(DeviceSources, VideoFileFeedsThePipeline) {
    const std::string path = test::outputPath("capture/two_frames.avi");
    try {
        cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(64, 48));
        if (!writer.isOpened()) GTEST_SKIP() << "this OpenCV cannot write MJPG .avi files";
        for (int i = 0; i < 3; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(40 * i, 100, 200)));
    } catch (const cv::Exception& exception) {
        GTEST_SKIP() << "cv::VideoWriter: " << exception.what();
    }
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource("video:" + path + "?map=64");
    ASSERT_TRUE(source.ok()) << source.error();
    for (int i = 0; i < 5; ++i) {  // more captures than frames: the file loops
        Result<EnvironmentCapture> captured = source.value()->capture();
        ASSERT_TRUE(captured.ok()) << captured.error();
        EXPECT_EQ(captured.value().equirect.width(), 64);
    }
    EXPECT_FALSE(openEnvironmentSource("video:/no/such/file.avi").ok());
}

// libcamera's vimc virtual camera, where the kernel has it; otherwise a clear "no camera" error and a skip.
TEST(DeviceSources, LibcameraAgainstVimcOrAClearError) {
    if (!capture::libcameraAvailable()) GTEST_SKIP() << "built without libcamera (GLINT_WITH_LIBCAMERA=OFF)";
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource("libcamera?size=640x480&map=64&timeout=3000");
    if (!source.ok()) {
        std::printf("libcamera: %s\n", source.error().c_str());
        EXPECT_NE(source.error().find("libcamera"), std::string::npos);
        std::error_code ignored;
        if (!std::filesystem::exists("/sys/module/vimc", ignored)) {
            GTEST_SKIP() << "no vimc kernel module (modprobe vimc) and no camera: " << source.error();
        }
        FAIL() << "vimc is loaded but libcamera did not open it: " << source.error();
    }
    Result<EnvironmentCapture> captured = source.value()->capture();
    ASSERT_TRUE(captured.ok()) << captured.error();
    std::printf("libcamera: %s delivered a %dx%d environment\n", source.value()->describe().c_str(), captured.value().equirect.width(),
                captured.value().equirect.height());
}

TEST(DeviceSources, DefaultAndImageSourcesStillWork) {
    Result<RadianceImage> studio = readEnvironment("default");
    ASSERT_TRUE(studio.ok());
    EXPECT_EQ(studio.value().width(), 1024);
    Result<RadianceImage> image = readEnvironment(testing::probe());
    ASSERT_TRUE(image.ok()) << image.error();
    Result<std::unique_ptr<EnvironmentSource>> file = openEnvironmentSource(testing::probe());
    ASSERT_TRUE(file.ok());
    EXPECT_FALSE(file.value()->live());
    EXPECT_FALSE(readEnvironment("").ok());
    EXPECT_FALSE(readEnvironment("/no/such/file.hdr").ok());
}

}  // namespace
}  // namespace glint
