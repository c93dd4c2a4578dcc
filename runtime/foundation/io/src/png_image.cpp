#include "io/png_image.h"

#include "io/image_decode.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace glint {

Result<bool> writePng(const Rgba8Image& image, const std::string& path) {
    try {
        const cv::Mat rgba(image.height(), image.width(), CV_8UC4, const_cast<Rgba8*>(image.data()));
        // Rendered frames are opaque: without the alpha channel and at the strongest compression they take about
        // two thirds of the space (the snapshot goldens live in the repository).
        const bool opaque = std::all_of(image.data(), image.data() + static_cast<std::size_t>(image.width()) * image.height(),
                                        [](const Rgba8& p) { return p.a == 255; });
        cv::Mat encoded;
        cv::cvtColor(rgba, encoded, opaque ? cv::COLOR_RGBA2BGR : cv::COLOR_RGBA2BGRA);
        if (!cv::imwrite(path, encoded, {cv::IMWRITE_PNG_COMPRESSION, 9})) return Error{"cannot write PNG '" + path + "'"};
    } catch (const cv::Exception& e) {
        return Error{"cannot write PNG '" + path + "'", Error{e.what()}};
    }
    return true;
}

Result<Rgba8Image> readImage8(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return Error{"cannot read image '" + path + "': no such file"};
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    if (file.bad()) return Error{"cannot read image '" + path + "': the file could not be read"};
    return decodeImage8(bytes, path);
}

Result<Rgba8Image> decodeImage8(std::span<const std::uint8_t> bytes, const std::string& name) {
    Result<cv::Mat> decoded = decodeImageBytes(bytes, cv::IMREAD_UNCHANGED);
    if (!decoded) return Error{"cannot read image '" + name + "'", decoded.failure()};
    const cv::Mat& bgra = decoded.value();
    if (bgra.depth() != CV_8U) return Error{"image '" + name + "' is not 8 bits per channel"};
    try {
        cv::Mat rgba;
        switch (bgra.channels()) {
            case 1: cv::cvtColor(bgra, rgba, cv::COLOR_GRAY2RGBA); break;
            case 3: cv::cvtColor(bgra, rgba, cv::COLOR_BGR2RGBA); break;
            case 4: cv::cvtColor(bgra, rgba, cv::COLOR_BGRA2RGBA); break;
            default: return Error{"image '" + name + "' has an unsupported channel count"};
        }
        Rgba8Image image(rgba.cols, rgba.rows);
        for (int y = 0; y < rgba.rows; ++y) {
            std::memcpy(&image.at(0, y), rgba.ptr(y), sizeof(Rgba8) * static_cast<std::size_t>(rgba.cols));
        }
        return image;
    } catch (const cv::Exception& e) {
        return Error{"cannot read image '" + name + "'", Error{e.what()}};
    }
}

}  // namespace glint
