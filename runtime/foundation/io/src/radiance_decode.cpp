#include "radiance_decode.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace glint {
namespace {

constexpr int kLargestSide = 1 << 16;
constexpr std::size_t kLongestHeaderLine = 4096;

// Reads the bytes in order; every read says whether the bytes held what it asked for.
class ByteReader {
public:
    explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

    std::size_t remaining() const { return bytes_.size() - position_; }

    // The next line without its '\n'; false at the end of the bytes or for a line longer than any header needs.
    bool line(std::string_view& out) {
        const std::size_t start = position_;
        while (position_ < bytes_.size() && bytes_[position_] != '\n') {
            if (position_ - start >= kLongestHeaderLine) return false;
            ++position_;
        }
        if (position_ == bytes_.size()) return false;
        out = std::string_view(reinterpret_cast<const char*>(bytes_.data()) + start, position_ - start);
        ++position_;
        return true;
    }

    bool read(std::uint8_t* out, std::size_t count) {
        if (remaining() < count) return false;
        std::copy_n(bytes_.data() + position_, count, out);
        position_ += count;
        return true;
    }

private:
    std::span<const std::uint8_t> bytes_;
    std::size_t position_ = 0;
};

struct Header {
    int width = 0;
    int height = 0;
    double exposure = 1.0;  // the product of the EXPOSURE lines
};

bool parseNumber(std::string_view text, double& value) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end != text.data();
}

// "-Y H +X W": rows from the top, pixels from the left, the only orientation in common use.
bool parseResolution(std::string_view text, Header& header) {
    int width = 0, height = 0;
    if (!text.starts_with("-Y ")) return false;
    text.remove_prefix(3);
    auto [afterHeight, heightError] = std::from_chars(text.data(), text.data() + text.size(), height);
    if (heightError != std::errc()) return false;
    text.remove_prefix(static_cast<std::size_t>(afterHeight - text.data()));
    if (!text.starts_with(" +X ")) return false;
    text.remove_prefix(4);
    auto [afterWidth, widthError] = std::from_chars(text.data(), text.data() + text.size(), width);
    if (widthError != std::errc()) return false;
    text.remove_prefix(static_cast<std::size_t>(afterWidth - text.data()));
    if (!text.empty() && text != "\r") return false;
    header.width = width;
    header.height = height;
    return true;
}

Result<Header> readHeader(ByteReader& reader) {
    Header header;
    std::string_view line;
    if (!reader.line(line)) return Error{"the Radiance header ends before its first line"};
    // Header lines follow the "#?RADIANCE" line up to an empty line.
    for (;;) {
        if (!reader.line(line)) return Error{"the Radiance header has no end (an empty line)"};
        if (line.empty() || line == "\r") break;
        if (line.starts_with("FORMAT=")) {
            const std::string_view format = line.substr(7);
            if (format != "32-bit_rle_rgbe" && format != "32-bit_rle_rgbe\r") {
                return Error{"Radiance format '" + std::string(format) + "' is not 32-bit_rle_rgbe"};
            }
        } else if (line.starts_with("EXPOSURE=")) {
            double exposure = 0.0;
            if (!parseNumber(line.substr(9), exposure) || !(exposure > 0.0) || !std::isfinite(exposure)) {
                return Error{"Radiance EXPOSURE '" + std::string(line.substr(9)) + "' is not a positive number"};
            }
            header.exposure *= exposure;
        }
    }
    if (!reader.line(line) || !parseResolution(line, header)) {
        return Error{"the Radiance resolution line '" + std::string(line.substr(0, 40)) +
                     "' is not '-Y HEIGHT +X WIDTH' (other orientations are not read)"};
    }
    if (header.width < 1 || header.height < 1 || header.width > kLargestSide || header.height > kLargestSide) {
        return Error{"Radiance image size " + std::to_string(header.width) + "x" + std::to_string(header.height) +
                     " is outside 1..65536 per side"};
    }
    if (!std::isfinite(1.0 / header.exposure)) return Error{"Radiance EXPOSURE product is out of range"};
    return header;
}

void storePixel(const std::uint8_t rgbe[4], float scale, float* bgr) {
    if (rgbe[3] == 0) {
        bgr[0] = bgr[1] = bgr[2] = 0.0f;
        return;
    }
    // Mantissas over 256 times two to the exponent less 128, as the format (and OpenCV) defines it.
    const float factor = std::ldexp(1.0f, static_cast<int>(rgbe[3]) - (128 + 8)) * scale;
    bgr[0] = static_cast<float>(rgbe[2]) * factor;
    bgr[1] = static_cast<float>(rgbe[1]) * factor;
    bgr[2] = static_cast<float>(rgbe[0]) * factor;
}

Result<void> readFlatPixels(ByteReader& reader, std::size_t count, float scale, float* bgr) {
    std::uint8_t rgbe[4];
    for (std::size_t i = 0; i < count; ++i, bgr += 3) {
        if (!reader.read(rgbe, 4)) return Error{"the Radiance pixel data ends early"};
        storePixel(rgbe, scale, bgr);
    }
    return {};
}

// One run-length scanline after its 4-byte start: each channel in turn, as runs (count > 128: one byte repeated
// count - 128 times) and literals (count bytes).
Result<void> readRunLengthScanline(ByteReader& reader, int width, std::vector<std::uint8_t>& channels) {
    for (int channel = 0; channel < 4; ++channel) {
        std::uint8_t* out = channels.data() + static_cast<std::size_t>(channel) * static_cast<std::size_t>(width);
        std::uint8_t* const end = out + width;
        while (out < end) {
            std::uint8_t count = 0;
            if (!reader.read(&count, 1)) return Error{"the Radiance pixel data ends early"};
            const bool run = count > 128;
            const std::size_t length = run ? count - 128u : count;
            if (length == 0 || length > static_cast<std::size_t>(end - out)) {
                return Error{"bad Radiance run-length data (a run of " + std::to_string(length) + " in a scanline of " +
                             std::to_string(width) + ")"};
            }
            if (run) {
                std::uint8_t value = 0;
                if (!reader.read(&value, 1)) return Error{"the Radiance pixel data ends early"};
                std::fill_n(out, length, value);
            } else if (!reader.read(out, length)) {
                return Error{"the Radiance pixel data ends early"};
            }
            out += length;
        }
    }
    return {};
}

Result<void> readPixels(ByteReader& reader, const Header& header, cv::Mat& image) {
    const float scale = static_cast<float>(1.0 / header.exposure);
    const int width = header.width;
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(header.height);
    float* bgr = image.ptr<float>();
    // Scanlines shorter than 8 or longer than 32767 pixels cannot be run-length encoded.
    if (width < 8 || width > 0x7fff) return readFlatPixels(reader, pixels, scale, bgr);
    std::vector<std::uint8_t> channels(static_cast<std::size_t>(width) * 4);
    for (int y = 0; y < header.height; ++y) {
        std::uint8_t start[4];
        if (!reader.read(start, 4)) return Error{"the Radiance pixel data ends early"};
        if (start[0] != 2 || start[1] != 2 || (start[2] & 0x80) != 0) {
            // Not run-length encoded: this pixel and every one after it are stored flat.
            storePixel(start, scale, bgr);
            return readFlatPixels(reader, pixels - static_cast<std::size_t>(y) * static_cast<std::size_t>(width) - 1, scale,
                                  bgr + 3);
        }
        if (((start[2] << 8) | start[3]) != width) {
            return Error{"a Radiance scanline claims " + std::to_string((start[2] << 8) | start[3]) + " pixels, expected " +
                         std::to_string(width)};
        }
        if (Result<void> read = readRunLengthScanline(reader, width, channels); !read) return read;
        for (int x = 0; x < width; ++x, bgr += 3) {
            const std::size_t w = static_cast<std::size_t>(width);
            const std::uint8_t rgbe[4] = {channels[static_cast<std::size_t>(x)], channels[w + static_cast<std::size_t>(x)],
                                          channels[2 * w + static_cast<std::size_t>(x)], channels[3 * w + static_cast<std::size_t>(x)]};
            storePixel(rgbe, scale, bgr);
        }
    }
    return {};
}

}  // namespace

bool isRadianceHdr(std::span<const std::uint8_t> bytes) {
    const std::string_view start(reinterpret_cast<const char*>(bytes.data()), std::min<std::size_t>(bytes.size(), 10));
    return start.starts_with("#?RADIANCE") || start.starts_with("#?RGBE");
}

Result<cv::Mat> decodeRadianceHdr(std::span<const std::uint8_t> bytes) {
    if (!isRadianceHdr(bytes)) return Error{"not a Radiance file (no '#?RADIANCE' line)"};
    ByteReader reader(bytes);
    Result<Header> header = readHeader(reader);
    if (!header) return header.failure();
    const std::size_t width = static_cast<std::size_t>(header.value().width);
    const std::size_t height = static_cast<std::size_t>(header.value().height);
    // The smallest pixel data for this size: per scanline a 4-byte start and, per channel, one 2-byte run for
    // each 127 pixels (flat data takes 4 bytes a pixel, more than that).
    const std::size_t smallest = height * (4 + 4 * 2 * ((width + 126) / 127));
    if (reader.remaining() < smallest) {
        return Error{"the Radiance file is too short for its " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels"};
    }
    cv::Mat image(header.value().height, header.value().width, CV_32FC3);
    if (Result<void> pixels = readPixels(reader, header.value(), image); !pixels) return pixels.failure();
    return image;
}

}  // namespace glint
