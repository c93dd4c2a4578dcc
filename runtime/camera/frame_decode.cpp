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

Result<bool> checkFrame(const RawFrame& frame, int width, int height) {
    if (frame.width <= 0 || frame.height <= 0) return Error{"frame has no pixels (" + describe(frame) + ")"};
    if (frame.width != width || frame.height != height) {
        return Error{"frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                     ", the camera is configured for " + std::to_string(width) + "x" +
                     std::to_string(height)};
    }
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

    return true;
}

// Calls visit(i, x, y) for each of the ascending row-major pixel indices; the row advances without a division.
template <typename Visit>
void forEachPixel(std::span<const std::uint32_t> pixels, int width, Visit visit) {
    const auto w = static_cast<std::uint32_t>(width);
    std::uint32_t y = 0, rowStart = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        while (pixels[i] >= rowStart + w) {
            ++y;
            rowStart += w;
        }
        visit(i, pixels[i] - rowStart, y);
    }
}

}  // namespace

Result<bool> decodeFrame(const RawFrame& frame, ImageView<Rgba8> out) {
    if (Result<bool> valid = checkFrame(frame, out.width(), out.height()); !valid) return valid;
    const std::size_t stride = static_cast<std::size_t>(rowBytes(frame));
    const std::uint8_t* bytes = frame.bytes.data();
    switch (frame.format) {
        case PixelFormat::Rgb24:
        case PixelFormat::Bgr24: {
            const bool rgb = frame.format == PixelFormat::Rgb24;
            for (int y = 0; y < frame.height; ++y) {
                const std::uint8_t* in = bytes + stride * static_cast<std::size_t>(y);
                Rgba8* row = out.row(y);
                for (int x = 0; x < frame.width; ++x, in += 3) {
                    row[x] = rgb ? Rgba8{in[0], in[1], in[2], 255} : Rgba8{in[2], in[1], in[0], 255};
                }
            }
            return true;
        }
        case PixelFormat::Yuyv: {
            for (int y = 0; y < frame.height; ++y) {
                const std::uint8_t* in = bytes + stride * static_cast<std::size_t>(y);
                Rgba8* row = out.row(y);
                for (int x = 0; x < frame.width; x += 2, in += 4) {
                    row[x] = yuvToRgb(in[0], in[1], in[3], frame.yuvFullRange);
                    row[x + 1] = yuvToRgb(in[2], in[1], in[3], frame.yuvFullRange);
                }
            }
            return true;
        }
        case PixelFormat::Nv12: {
            const std::uint8_t* chroma = bytes + stride * static_cast<std::size_t>(frame.height);
            for (int y = 0; y < frame.height; ++y) {
                const std::uint8_t* luma = bytes + stride * static_cast<std::size_t>(y);
                const std::uint8_t* cbcr = chroma + stride * static_cast<std::size_t>(y / 2);
                Rgba8* row = out.row(y);
                for (int x = 0; x < frame.width; ++x) {
                    const int pair = (x / 2) * 2;
                    row[x] = yuvToRgb(luma[x], cbcr[pair], cbcr[pair + 1], frame.yuvFullRange);
                }
            }
            return true;
        }
        case PixelFormat::Mjpeg: {
            if (frame.bytes.empty()) return Error{"empty MJPEG frame"};
            Result<cv::Mat> decoded = decodeImageBytes(frame.bytes, cv::IMREAD_COLOR);
            if (!decoded) return Error{"corrupt MJPEG frame (" + std::to_string(frame.bytes.size()) + " bytes): " + decoded.error()};
            const cv::Mat& bgr = decoded.value();
            if (bgr.cols != frame.width || bgr.rows != frame.height || bgr.type() != CV_8UC3) {
                return Error{"MJPEG frame decodes to " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                             ", expected " + describe(frame)};
            }
            for (int y = 0; y < frame.height; ++y) {
                const std::uint8_t* in = bgr.ptr<std::uint8_t>(y);
                Rgba8* row = out.row(y);
                for (int x = 0; x < frame.width; ++x, in += 3) row[x] = {in[2], in[1], in[0], 255};
            }
            return true;
        }
    }
    return Error{"unknown pixel format"};
}

Result<bool> decodePixels(const RawFrame& frame, int width, int height, std::span<const std::uint32_t> pixels, Rgba8* out,
                          Rgba8Image& scratch) {
    if (Result<bool> valid = checkFrame(frame, width, height); !valid) return valid;
    if (frame.format == PixelFormat::Mjpeg) {
        if (scratch.width() != width || scratch.height() != height) scratch = Rgba8Image(width, height);
        if (Result<bool> decoded = decodeFrame(frame, scratch.view()); !decoded) return decoded;
        for (std::size_t i = 0; i < pixels.size(); ++i) out[i] = scratch.data()[pixels[i]];
        return true;
    }
    const std::size_t stride = static_cast<std::size_t>(rowBytes(frame));
    const std::uint8_t* bytes = frame.bytes.data();
    const std::uint8_t* chroma = bytes + stride * static_cast<std::size_t>(height);  // NV12
    const bool fullRange = frame.yuvFullRange;
    switch (frame.format) {
        case PixelFormat::Rgb24:
            forEachPixel(pixels, width, [&](std::size_t i, std::uint32_t x, std::uint32_t y) {
                const std::uint8_t* in = bytes + stride * y + 3 * x;
                out[i] = {in[0], in[1], in[2], 255};
            });
            break;
        case PixelFormat::Bgr24:
            forEachPixel(pixels, width, [&](std::size_t i, std::uint32_t x, std::uint32_t y) {
                const std::uint8_t* in = bytes + stride * y + 3 * x;
                out[i] = {in[2], in[1], in[0], 255};
            });
            break;
        case PixelFormat::Yuyv:
            forEachPixel(pixels, width, [&](std::size_t i, std::uint32_t x, std::uint32_t y) {
                const std::uint8_t* pair = bytes + stride * y + 4 * (x / 2);
                out[i] = yuvToRgb(pair[2 * (x % 2)], pair[1], pair[3], fullRange);
            });
            break;
        case PixelFormat::Nv12:
            forEachPixel(pixels, width, [&](std::size_t i, std::uint32_t x, std::uint32_t y) {
                const std::uint8_t* cbcr = chroma + stride * (y / 2) + 2 * (x / 2);
                out[i] = yuvToRgb(bytes[stride * y + x], cbcr[0], cbcr[1], fullRange);
            });
            break;
        case PixelFormat::Mjpeg: break;
    }
    return true;
}

}  // namespace glint::camera
