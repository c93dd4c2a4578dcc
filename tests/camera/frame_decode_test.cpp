#include "camera/frame_decode.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>

namespace glint {
namespace {

using camera::PixelFormat;
using camera::RawFrame;

RawFrame frameOf(PixelFormat format, int width, int height, std::vector<std::uint8_t> bytes, int stride = 0) {
    RawFrame frame;
    frame.format = format;
    frame.width = width;
    frame.height = height;
    frame.strideBytes = stride;
    frame.bytes = std::move(bytes);
    return frame;
}

TEST(FrameDecode, PackedRgbOrdersFollowMemory) {
    Rgba8Image out(2, 1);
    ASSERT_TRUE(camera::decodeFrame(frameOf(PixelFormat::Rgb24, 2, 1, {10, 20, 30, 40, 50, 60}), out.view()).ok());
    EXPECT_EQ(out.at(0, 0), (Rgba8{10, 20, 30, 255}));
    ASSERT_TRUE(camera::decodeFrame(frameOf(PixelFormat::Bgr24, 2, 1, {10, 20, 30, 40, 50, 60}), out.view()).ok());
    EXPECT_EQ(out.at(1, 0), (Rgba8{60, 50, 40, 255}));
    // A padded stride is skipped, not read as pixels.
    Rgba8Image tall(1, 2);
    ASSERT_TRUE(camera::decodeFrame(frameOf(PixelFormat::Rgb24, 1, 2, {1, 2, 3, 99, 4, 5, 6, 99}, 4), tall.view()).ok());
    EXPECT_EQ(tall.at(0, 1), (Rgba8{4, 5, 6, 255}));
}

// A stride reads the pixel at the centre of each stride x stride block (s i + s / 2) in every format, the same
// pixel the whole-frame decode gives there.
TEST(FrameDecode, StrideReadsTheBlockCentresOfEveryFormat) {
    constexpr int width = 8, height = 6, stride = 3;
    std::vector<std::uint8_t> rgb, yuyv, nv12(width * height + width * height / 2);
    for (int i = 0; i < width * height; ++i) {
        for (int c = 0; c < 3; ++c) rgb.push_back(static_cast<std::uint8_t>(7 * i + 50 * c));
        nv12[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(16 + 4 * i);
    }
    for (int i = 0; i < width * height; i += 2) {
        for (int v : {40 + 3 * i, 100 + i, 41 + 3 * i, 160 - i}) yuyv.push_back(static_cast<std::uint8_t>(v));
    }
    for (std::size_t i = width * height; i < nv12.size(); ++i) nv12[i] = static_cast<std::uint8_t>(90 + 5 * i % 80);
    for (const RawFrame& frame : {frameOf(PixelFormat::Rgb24, width, height, rgb), frameOf(PixelFormat::Bgr24, width, height, rgb),
                                  frameOf(PixelFormat::Yuyv, width, height, yuyv), frameOf(PixelFormat::Nv12, width, height, nv12)}) {
        Rgba8Image whole(width, height), grid(width / stride, height / stride);
        ASSERT_TRUE(camera::decodeFrame(frame, whole.view()).ok());
        ASSERT_TRUE(camera::decodeFrame(frame, grid.view(), stride).ok());
        for (int y = 0; y < grid.height(); ++y)
            for (int x = 0; x < grid.width(); ++x) EXPECT_EQ(grid.at(x, y), whole.at(stride * x + 1, stride * y + 1));
        EXPECT_FALSE(camera::decodeFrame(frame, whole.view(), stride).ok());  // the output must be the grid's size
    }
}

TEST(FrameDecode, YuvGreyAndPrimariesDecodeToBt601) {
    Rgba8Image out(2, 2);
    // Limited range: Y 235 with neutral chroma is white, Y 16 black.
    ASSERT_TRUE(camera::decodeFrame(frameOf(PixelFormat::Yuyv, 2, 1, {235, 128, 16, 128}), Rgba8Image(2, 1).view()).ok());
    Rgba8Image line(2, 1);
    ASSERT_TRUE(camera::decodeFrame(frameOf(PixelFormat::Yuyv, 2, 1, {235, 128, 16, 128}), line.view()).ok());
    EXPECT_EQ(line.at(0, 0), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(line.at(1, 0), (Rgba8{0, 0, 0, 255}));
    // BT.601 limited-range red (Y 81, Cb 90, Cr 240).
    ASSERT_TRUE(camera::decodeFrame(frameOf(PixelFormat::Yuyv, 2, 1, {81, 90, 81, 240}), line.view()).ok());
    std::printf("YUYV red decodes to (%d, %d, %d) (expected about 255, 0, 0 within 2)\n", line.at(0, 0).r, line.at(0, 0).g, line.at(0, 0).b);
    EXPECT_NEAR(line.at(0, 0).r, 255, 2);
    EXPECT_NEAR(line.at(0, 0).g, 0, 2);
    EXPECT_NEAR(line.at(0, 0).b, 0, 2);
    // NV12: 2x2 luma then one CbCr pair.
    ASSERT_TRUE(camera::decodeFrame(frameOf(PixelFormat::Nv12, 2, 2, {81, 81, 81, 81, 90, 240}), out.view()).ok());
    EXPECT_EQ(out.at(1, 1), line.at(0, 0));
}

TEST(FrameDecode, MjpegRoundTripsAndCorruptStreamsAreErrors) {
    cv::Mat image(24, 32, CV_8UC3, cv::Scalar(40, 120, 200));
    std::vector<std::uint8_t> encoded;
    ASSERT_TRUE(cv::imencode(".jpg", image, encoded));
    Rgba8Image out(32, 24);
    Result<void> decoded = camera::decodeFrame(frameOf(PixelFormat::Mjpeg, 32, 24, encoded), out.view());
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    EXPECT_NEAR(out.at(5, 5).r, 200, 3);
    EXPECT_NEAR(out.at(5, 5).b, 40, 3);
    std::vector<std::uint8_t> corrupt(encoded.size(), 0x5a);
    Result<void> bad = camera::decodeFrame(frameOf(PixelFormat::Mjpeg, 32, 24, corrupt), out.view());
    ASSERT_FALSE(bad.ok());
    std::printf("corrupt MJPEG: %s\n", bad.error().c_str());
    std::vector<std::uint8_t> truncated(encoded.begin(), encoded.begin() + static_cast<std::ptrdiff_t>(encoded.size() / 3));
    EXPECT_FALSE(camera::decodeFrame(frameOf(PixelFormat::Mjpeg, 32, 24, truncated), out.view()).ok() &&
                 out.at(31, 23).r == 200);  // a truncated JPEG must not read past its bytes (it may decode partly)
    Rgba8Image wrong(16, 24);
    EXPECT_FALSE(camera::decodeFrame(frameOf(PixelFormat::Mjpeg, 16, 24, encoded), wrong.view()).ok());
}

TEST(FrameDecode, ShortFramesAndBadStridesAreErrors) {
    Rgba8Image out(4, 4);
    Result<void> shortFrame = camera::decodeFrame(frameOf(PixelFormat::Rgb24, 4, 4, std::vector<std::uint8_t>(47)), out.view());
    ASSERT_FALSE(shortFrame.ok());
    std::printf("short frame: %s\n", shortFrame.error().c_str());
    EXPECT_NE(shortFrame.error().find("short frame"), std::string::npos);
    EXPECT_FALSE(camera::decodeFrame(frameOf(PixelFormat::Nv12, 4, 4, std::vector<std::uint8_t>(20)), out.view()).ok());
    EXPECT_FALSE(camera::decodeFrame(frameOf(PixelFormat::Yuyv, 4, 4, std::vector<std::uint8_t>(64), 6), out.view()).ok());
    EXPECT_FALSE(camera::decodeFrame(frameOf(PixelFormat::Rgb24, 3, 4, std::vector<std::uint8_t>(36)), out.view()).ok());
    EXPECT_FALSE(camera::decodeFrame(frameOf(PixelFormat::Yuyv, 3, 4, std::vector<std::uint8_t>(24)), Rgba8Image(3, 4).view()).ok());
}

}  // namespace
}  // namespace glint
