#include "camera/frame_decode.h"

#include "io/image_decode.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace glint::camera {
namespace {

int bytesPerPixel(PixelFormat format) {
    switch (format) {
        case PixelFormat::Rgb24:
        case PixelFormat::Bgr24: return 3;
        case PixelFormat::Yuyv: return 2;
        case PixelFormat::Nv12: return 1;
        case PixelFormat::Mjpeg: return 0;
    }
    return 0;
}

int rowBytes(const RawFrame& frame) {
    return frame.strideBytes > 0 ? frame.strideBytes : frame.width * bytesPerPixel(frame.format);
}

unsigned char clampByte(float value) {
    return static_cast<unsigned char>(std::clamp(std::lround(value), 0L, 255L));
}

// BT.601: limited range maps Y 16..235 and Cb/Cr 16..240; full range (JPEG/sYCC) uses 0..255 for all three.
Rgba8 yuvToRgb(int y, int cb, int cr, bool fullRange) {
    float luma = static_cast<float>(y);
    float blue = static_cast<float>(cb - 128);
    float red = static_cast<float>(cr - 128);
    if (!fullRange) {
        luma = (luma - 16.0f) * (255.0f / 219.0f);
        blue *= 255.0f / 224.0f;
        red *= 255.0f / 224.0f;
    }
    return {clampByte(luma + 1.402f * red), clampByte(luma - 0.344136f * blue - 0.714136f * red),
            clampByte(luma + 1.772f * blue), 255};
}

std::string describe(const RawFrame& frame) {
    return std::to_string(frame.width) + "x" + std::to_string(frame.height) + " " +
           std::string(pixelFormatName(frame.format));
}

}  // namespace

std::string_view pixelFormatName(PixelFormat format) {
    switch (format) {
        case PixelFormat::Rgb24: return "RGB24";
        case PixelFormat::Bgr24: return "BGR24";
        case PixelFormat::Yuyv: return "YUYV";
        case PixelFormat::Nv12: return "NV12";
        case PixelFormat::Mjpeg: return "MJPEG";
    }
    return "unknown";
}

std::size_t requiredFrameBytes(const RawFrame& frame) {
    if (frame.format == PixelFormat::Mjpeg || frame.width <= 0 || frame.height <= 0) return 0;
    const auto stride = static_cast<std::size_t>(rowBytes(frame));
    const auto rows = static_cast<std::size_t>(frame.height);
    if (frame.format == PixelFormat::Nv12) return stride * rows + stride * ((rows + 1) / 2);
    return stride * rows;
}

namespace {

Result<void> checkFrame(const RawFrame& frame) {
    if (frame.width <= 0 || frame.height <= 0) return Error{"frame has no pixels (" + describe(frame) + ")"};
    if (frame.format == PixelFormat::Yuyv && frame.width % 2 != 0) {
        return Error{"YUYV frame width " + std::to_string(frame.width) + " is odd"};
    }
    if (frame.format == PixelFormat::Nv12 && (frame.width % 2 != 0 || frame.height % 2 != 0)) {
        return Error{"NV12 frame size " + describe(frame) + " is not even"};
    }
    if (frame.format != PixelFormat::Mjpeg) {
        if (frame.strideBytes != 0 && frame.strideBytes < frame.width * bytesPerPixel(frame.format)) {
            return Error{"stride " + std::to_string(frame.strideBytes) + " bytes is shorter than a row of a " +
                         describe(frame) + " frame"};
        }
        const std::size_t required = requiredFrameBytes(frame);
        if (frame.bytes.size() < required) {
            return Error{"short frame: " + std::to_string(frame.bytes.size()) + " bytes, a " + describe(frame) +
                         " frame needs " + std::to_string(required)};
        }
    }

    return {};
}

}  // namespace

Result<void> decodeFrame(const RawFrame& frame, ImageView<Rgba8> out, int stride) {
    if (stride < 1) return Error{"decode stride " + std::to_string(stride) + " is below 1"};
    if (Result<void> valid = checkFrame(frame); !valid) return valid;
    if (out.width() != frame.width / stride || out.height() != frame.height / stride) {
        return Error{"frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", every " +
                     std::to_string(stride) + ". pixel of it is " + std::to_string(frame.width / stride) + "x" +
                     std::to_string(frame.height / stride) + ", the output is " + std::to_string(out.width()) + "x" +
                     std::to_string(out.height())};
    }
    const std::size_t rowStride = static_cast<std::size_t>(rowBytes(frame));
    const std::uint8_t* bytes = frame.bytes.data();
    const int offset = stride / 2;
    // Output pixel (x, y) is the frame's pixel (column(x), line(y)).
    const auto column = [&](int x) { return static_cast<std::size_t>(x * stride + offset); };
    const auto line = [&](int y) { return static_cast<std::size_t>(y * stride + offset); };
    const bool fullRange = frame.yuvFullRange;
    switch (frame.format) {
        case PixelFormat::Rgb24:
        case PixelFormat::Bgr24: {
            const bool rgb = frame.format == PixelFormat::Rgb24;
            for (int y = 0; y < out.height(); ++y) {
                const std::uint8_t* in = bytes + rowStride * line(y);
                Rgba8* row = out.row(y);
                for (int x = 0; x < out.width(); ++x) {
                    const std::uint8_t* pixel = in + 3 * column(x);
                    row[x] = rgb ? Rgba8{pixel[0], pixel[1], pixel[2], 255} : Rgba8{pixel[2], pixel[1], pixel[0], 255};
                }
            }
            return {};
        }
        case PixelFormat::Yuyv: {
            for (int y = 0; y < out.height(); ++y) {
                const std::uint8_t* in = bytes + rowStride * line(y);
                Rgba8* row = out.row(y);
                for (int x = 0; x < out.width(); ++x) {
                    const std::size_t px = column(x);
                    const std::uint8_t* pair = in + 4 * (px / 2);
                    row[x] = yuvToRgb(pair[2 * (px % 2)], pair[1], pair[3], fullRange);
                }
            }
            return {};
        }
        case PixelFormat::Nv12: {
            const std::uint8_t* chroma = bytes + rowStride * static_cast<std::size_t>(frame.height);
            for (int y = 0; y < out.height(); ++y) {
                const std::uint8_t* luma = bytes + rowStride * line(y);
                const std::uint8_t* cbcr = chroma + rowStride * (line(y) / 2);
                Rgba8* row = out.row(y);
                for (int x = 0; x < out.width(); ++x) {
                    const std::size_t px = column(x);
                    row[x] = yuvToRgb(luma[px], cbcr[2 * (px / 2)], cbcr[2 * (px / 2) + 1], fullRange);
                }
            }
            return {};
        }
        case PixelFormat::Mjpeg: {
            if (frame.bytes.empty()) return Error{"empty MJPEG frame"};
            Result<cv::Mat> decoded = decodeImageBytes(frame.bytes, cv::IMREAD_COLOR);
            if (!decoded) return Error{"corrupt MJPEG frame (" + std::to_string(frame.bytes.size()) + " bytes)", decoded.failure()};
            const cv::Mat& bgr = decoded.value();
            if (bgr.cols != frame.width || bgr.rows != frame.height || bgr.type() != CV_8UC3) {
                return Error{"MJPEG frame decodes to " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                             ", expected " + describe(frame)};
            }
            for (int y = 0; y < out.height(); ++y) {
                const std::uint8_t* in = bgr.ptr<std::uint8_t>(static_cast<int>(line(y)));
                Rgba8* row = out.row(y);
                for (int x = 0; x < out.width(); ++x) {
                    const std::uint8_t* pixel = in + 3 * column(x);
                    row[x] = {pixel[2], pixel[1], pixel[0], 255};
                }
            }
            return {};
        }
    }
    return Error{"unknown pixel format"};
}

}  // namespace glint::camera
