#include "lighting/environment_image.h"

#include "io/image_decode.h"

#include <glm/common.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

namespace glint {
namespace {

// OpenCV 4.6 reads EXR only when OPENCV_IO_ENABLE_OPENEXR is set before its first EXR decode; an existing value
// set by the application wins.
void enableOpenExr() {
    static std::once_flag once;
    std::call_once(once, [] { setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0); });
}

Error readError(const std::string& path, Error reason) {
    return Error{"cannot read environment image '" + path + "'", std::move(reason)};
}

// The sRGB decoding curve (IEC 61966-2-1), the default camera response of CONVENTIONS.md.
float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// Any channel count to three: grey is replicated, alpha dropped; OpenCV's BGR order becomes RGB.
glm::vec3 rgbFromChannels(const float* pixel, int channels) {
    if (channels < 3) return glm::vec3(pixel[0]);
    return {pixel[2], pixel[1], pixel[0]};
}

Result<RadianceImage> decode(const cv::Mat& mat, const std::string& name) {
    const int channels = mat.channels();
    if (channels < 1 || channels > 4) return readError(name, Error{std::to_string(channels) + " channels per pixel"});
    const int depth = mat.depth();
    const bool displayReferred = depth == CV_8U || depth == CV_16U;
    cv::Mat values;
    switch (depth) {
        case CV_8U: mat.convertTo(values, CV_32F, 1.0 / 255.0); break;
        case CV_16U: mat.convertTo(values, CV_32F, 1.0 / 65535.0); break;
        case CV_16F:
        case CV_32F:
        case CV_64F: mat.convertTo(values, CV_32F); break;
        default: return readError(name, Error{"unsupported pixel depth " + std::to_string(depth)});
    }
    RadianceImage image(values.cols, values.rows);
    for (int y = 0; y < values.rows; ++y) {
        const float* row = values.ptr<float>(y);
        for (int x = 0; x < values.cols; ++x) {
            const float* pixel = row + static_cast<std::ptrdiff_t>(x) * channels;
            for (int c = 0; c < std::min(channels, 3); ++c) {
                if (!std::isfinite(pixel[c])) {
                    return Error{"environment image '" + name + "' has a non-finite value (" + std::to_string(pixel[c]) +
                                 ") at pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")"};
                }
            }
            glm::vec3 radiance = rgbFromChannels(pixel, channels);
            if (displayReferred) {
                radiance = {srgbToLinear(radiance.r), srgbToLinear(radiance.g), srgbToLinear(radiance.b)};
            }
            // Lossy EXR compression can ring slightly below zero; radiance cannot be negative.
            image.at(x, y) = glm::max(radiance, glm::vec3(0.0f));
        }
    }
    return image;
}

}  // namespace

Result<RadianceImage> loadEnvironmentImage(const std::string& path) {
    std::error_code status;
    if (!std::filesystem::is_regular_file(path, status)) return readError(path, Error{"no such file"});
    std::ifstream file(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    if (file.bad()) return readError(path, Error{"the file could not be read"});
    return decodeEnvironmentImage(bytes, path);
}

Result<RadianceImage> decodeEnvironmentImage(std::span<const std::uint8_t> bytes, const std::string& name) {
    enableOpenExr();
    Result<cv::Mat> decoded = decodeImageBytes(bytes, cv::IMREAD_UNCHANGED);
    if (!decoded) return readError(name, decoded.failure());
    try {
        return decode(decoded.value(), name);
    } catch (const cv::Exception& exception) {
        return readError(name, Error{exception.what()});
    } catch (const std::exception& exception) {
        return readError(name, Error{exception.what()});
    }
}

Result<void> writeRadianceHdr(const std::string& path, RadianceView image) {
    if (image.empty()) return Error{"cannot write environment image '" + path + "': the image is empty"};
    try {
        cv::Mat bgr(image.height(), image.width(), CV_32FC3);
        for (int y = 0; y < image.height(); ++y) {
            const glm::vec3* row = image.row(y);
            float* out = bgr.ptr<float>(y);
            for (int x = 0; x < image.width(); ++x) {
                // RGBE stores neither negative values nor NaN; keep the file well formed.
                const glm::vec3 radiance = glm::max(row[x], glm::vec3(0.0f));
                out[3 * x + 0] = std::isfinite(radiance.b) ? radiance.b : 0.0f;
                out[3 * x + 1] = std::isfinite(radiance.g) ? radiance.g : 0.0f;
                out[3 * x + 2] = std::isfinite(radiance.r) ? radiance.r : 0.0f;
            }
        }
        // Encode by format, not by the path's extension, so that the file is Radiance whatever it is called.
        std::vector<uchar> bytes;
        if (!cv::imencode(".hdr", bgr, bytes)) return Error{"cannot write environment image '" + path + "': encoding failed"};
        std::ofstream file(path, std::ios::binary);
        file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        file.close();
        if (!file) return Error{"cannot write environment image '" + path + "': the file could not be written"};
        return {};
    } catch (const cv::Exception& exception) {
        return Error{"cannot write environment image '" + path + "'", Error{exception.what()}};
    }
}

}  // namespace glint
