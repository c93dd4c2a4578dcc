#include "lighting/environment_image.h"

#include "test_probes.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

namespace glint {
namespace {

std::string outputPath(const std::string& name) {
    std::filesystem::create_directories(GLINT_TEST_OUTPUT_DIR "/lighting");
    return std::string(GLINT_TEST_OUTPUT_DIR "/lighting/") + name;
}

TEST(EnvironmentImage, RadianceHdrKeepsAbsoluteValues) {
    RadianceImage image(8, 4, glm::vec3(0.25f, 0.5f, 1.0f));
    image.at(3, 2) = glm::vec3(3000.0f, 1.5f, 0.01f);
    const std::string path = outputPath("absolute.hdr");
    ASSERT_TRUE(writeRadianceHdr(path, image.view()).ok());
    const Result<RadianceImage> loaded = loadEnvironmentImage(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    const glm::vec3 bright = loaded.value().at(3, 2);
    // RGBE keeps 8 mantissa bits against the largest channel: 3000 within 1/256, and R, G, B stay in order.
    const double error = std::abs(bright.r - 3000.0) / 3000.0;
    std::printf("3000 written to .hdr and read back: %.2f, relative error %.4f (bound 1/256 = 0.0039)\n", bright.r, error);
    EXPECT_LT(error, 1.0 / 256.0);
    EXPECT_NEAR(loaded.value().at(0, 0).b, 1.0f, 1.0f / 256.0f);
    EXPECT_NEAR(loaded.value().at(0, 0).r, 0.25f, 1.0f / 256.0f);
}

TEST(EnvironmentImage, ShippedProbesLoadWithTheirHighlights) {
    for (const testing::Probe& probe : testing::kProbes) {
        const Result<RadianceImage> loaded = loadEnvironmentImage(testing::probePath(probe));
        ASSERT_TRUE(loaded.ok()) << loaded.error();
        EXPECT_EQ(loaded.value().width(), 256);
        EXPECT_EQ(loaded.value().height(), 128);
        float brightest = 0.0f;
        for (int y = 0; y < 128; ++y) {
            for (int x = 0; x < 256; ++x) brightest = std::max(brightest, loaded.value().at(x, y).r);
        }
        std::printf("%s: brightest red %.1f (an HDR probe: above 100)\n", probe.name, brightest);
        EXPECT_GT(brightest, 100.0f) << probe.name << " lost its absolute values";
    }
}

TEST(EnvironmentImage, NanIsAnErrorNamingFileAndPixel) {
    // OpenCV writes float EXR only when enabled; the loader sets the variable too, but the write comes first.
    setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0);
    cv::Mat bgr(4, 6, CV_32FC3, cv::Scalar(1.0, 1.0, 1.0));
    bgr.at<cv::Vec3f>(2, 5)[1] = std::numeric_limits<float>::quiet_NaN();
    const std::string path = outputPath("nan.exr");
    ASSERT_TRUE(cv::imwrite(path, bgr));
    const Result<RadianceImage> loaded = loadEnvironmentImage(path);
    ASSERT_FALSE(loaded.ok());
    std::printf("NaN in EXR: \"%s\"\n", loaded.error().c_str());
    EXPECT_NE(loaded.error().find(path), std::string::npos);
    EXPECT_NE(loaded.error().find("(5, 2)"), std::string::npos);
}

TEST(EnvironmentImage, NegativeExrValuesClampToZero) {
    setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0);
    cv::Mat bgr(2, 2, CV_32FC3, cv::Scalar(-0.5, 2.0, 4.0));
    const std::string path = outputPath("negative.exr");
    ASSERT_TRUE(cv::imwrite(path, bgr));
    const Result<RadianceImage> loaded = loadEnvironmentImage(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    EXPECT_EQ(loaded.value().at(0, 0).b, 0.0f);
    EXPECT_NEAR(loaded.value().at(0, 0).r, 4.0f, 1e-3f);
}

TEST(EnvironmentImage, TruncatedOrCorruptHdrIsAnErrorNotACrash) {
    RadianceImage image(64, 32, glm::vec3(0.5f));
    const std::string good = outputPath("good.hdr");
    ASSERT_TRUE(writeRadianceHdr(good, image.view()).ok());
    std::ifstream in(good, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

    const std::string truncated = outputPath("truncated.hdr");
    std::ofstream(truncated, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 3));
    const std::string headerOnly = outputPath("header_only.hdr");
    std::ofstream(headerOnly, std::ios::binary) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 32 +X 64\n";
    const std::string garbage = outputPath("garbage.hdr");
    std::ofstream(garbage, std::ios::binary) << "this is not an image at all";
    const std::string empty = outputPath("empty.hdr");
    std::ofstream(empty, std::ios::binary).flush();

    for (const std::string& path : {truncated, headerOnly, garbage, empty}) {
        const Result<RadianceImage> loaded = loadEnvironmentImage(path);
        ASSERT_FALSE(loaded.ok()) << path << " loaded as " << loaded.value().width() << "x" << loaded.value().height();
        std::printf("corrupt input: \"%s\"\n", loaded.error().c_str());
        EXPECT_NE(loaded.error().find(path), std::string::npos);
        EXPECT_NE(loaded.error().find("cannot read environment image"), std::string::npos);
    }
}

TEST(EnvironmentImage, MissingFileIsAnErrorNamingThePath) {
    const std::string path = outputPath("does_not_exist.hdr");
    const Result<RadianceImage> loaded = loadEnvironmentImage(path);
    ASSERT_FALSE(loaded.ok());
    std::printf("missing file: \"%s\"\n", loaded.error().c_str());
    EXPECT_NE(loaded.error().find("cannot read environment image '" + path + "'"), std::string::npos);
}

TEST(EnvironmentImage, PngIsSrgbDecoded) {
    cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(188, 188, 188));
    const std::string path = outputPath("srgb188.png");
    ASSERT_TRUE(cv::imwrite(path, bgr));
    const Result<RadianceImage> loaded = loadEnvironmentImage(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    const float linear = loaded.value().at(1, 1).g;
    std::printf("PNG 188 decodes to %.4f (expected 0.5029 within 1e-3)\n", linear);
    EXPECT_NEAR(linear, 0.5029f, 1e-3f);
}

TEST(EnvironmentImage, GreyAndAlphaPngsBecomeRgb) {
    cv::Mat grey(2, 3, CV_16UC1, cv::Scalar(65535));
    const std::string greyPath = outputPath("grey16.png");
    ASSERT_TRUE(cv::imwrite(greyPath, grey));
    const Result<RadianceImage> greyLoaded = loadEnvironmentImage(greyPath);
    ASSERT_TRUE(greyLoaded.ok()) << greyLoaded.error();
    EXPECT_NEAR(greyLoaded.value().at(2, 1).b, 1.0f, 1e-5f);

    cv::Mat bgra(2, 2, CV_8UC4, cv::Scalar(0, 0, 255, 10));
    const std::string alphaPath = outputPath("alpha.png");
    ASSERT_TRUE(cv::imwrite(alphaPath, bgra));
    const Result<RadianceImage> alphaLoaded = loadEnvironmentImage(alphaPath);
    ASSERT_TRUE(alphaLoaded.ok()) << alphaLoaded.error();
    EXPECT_NEAR(alphaLoaded.value().at(0, 0).r, 1.0f, 1e-5f);  // BGR became RGB, alpha dropped
    EXPECT_NEAR(alphaLoaded.value().at(0, 0).b, 0.0f, 1e-5f);
}

}  // namespace
}  // namespace glint
