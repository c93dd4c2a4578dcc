#include "exr_header_check.h"

#include <map>
#include <string>

namespace glint {
namespace {

std::uint32_t littleEndian32(const std::uint8_t* bytes) {
    return static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 |
           static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
}

// The standard attribute types OpenEXR reads as a fixed number of bytes whatever size the file declares.
const std::map<std::string, std::size_t>& fixedSizes() {
    static const std::map<std::string, std::size_t> sizes = {
        {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1}, {"deepImageState", 1},
        {"double", 8}, {"envmap", 1}, {"float", 4}, {"int", 4}, {"keycode", 28}, {"lineOrder", 1},
        {"m33f", 36}, {"m33d", 72}, {"m44f", 64}, {"m44d", 128}, {"rational", 8}, {"tiledesc", 9},
        {"timecode", 8}, {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}};
    return sizes;
}

// The end of a NUL-terminated string of 1..`longest` characters at `at`, before `end`; 0 when there is none.
std::size_t nameEnd(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t end, std::size_t longest) {
    for (std::size_t i = at; i < end && i <= at + longest; ++i) {
        if (bytes[i] == 0) return i > at ? i : 0;
    }
    return 0;
}

// Whether a value of `type` with `size` bytes at `at` is laid out as OpenEXR reads that type.
bool valueMatchesType(std::span<const std::uint8_t> bytes, const std::string& type, std::size_t at, std::size_t size) {
    if (const auto fixed = fixedSizes().find(type); fixed != fixedSizes().end()) return size == fixed->second;
    const std::size_t end = at + size;
    if (type == "chlist") {
        // Channels (a name, then 16 bytes: pixel type, linear flag, reserved, x and y sampling) up to an empty name.
        while (at < end && bytes[at] != 0) {
            const std::size_t name = nameEnd(bytes, at, end, 255);
            if (name == 0 || end - name - 1 < 16) return false;
            at = name + 1 + 16;
        }
        return at + 1 == end;
    }
    if (type == "preview") {
        if (size < 8) return false;
        const std::uint64_t pixels = std::uint64_t{littleEndian32(bytes.data() + at)} * littleEndian32(bytes.data() + at + 4);
        return pixels <= (size - 8) / 4 && 8 + 4 * pixels == size;
    }
    // Strings, vectors and types OpenEXR does not know are read at the declared size, which fits in the file.
    return true;
}

std::int32_t signed32(const std::uint8_t* bytes) { return static_cast<std::int32_t>(littleEndian32(bytes)); }

// OpenEXR sizes its line and tile buffers from the data window and the tile size before it reads a pixel, so
// those are bounded too: 65536 pixels a side, a tile of at most 2^24 pixels.
constexpr std::int64_t kLongestSide = 65536;

Result<void> checkSizes(std::span<const std::uint8_t> bytes, const std::string& name, std::size_t at) {
    if (name == "dataWindow") {
        const std::int64_t width = std::int64_t{signed32(bytes.data() + at + 8)} - signed32(bytes.data() + at) + 1;
        const std::int64_t height = std::int64_t{signed32(bytes.data() + at + 12)} - signed32(bytes.data() + at + 4) + 1;
        if (width < 1 || height < 1 || width > kLongestSide || height > kLongestSide) {
            return Error{"the OpenEXR data window is " + std::to_string(width) + "x" + std::to_string(height) +
                         ", outside 1.." + std::to_string(kLongestSide) + " a side"};
        }
    }
    if (name == "tiles") {
        const std::uint64_t width = littleEndian32(bytes.data() + at), height = littleEndian32(bytes.data() + at + 4);
        if (width < 1 || height < 1 || width * height > (std::uint64_t{1} << 24)) {
            return Error{"the OpenEXR tiles are " + std::to_string(width) + "x" + std::to_string(height) +
                         ", more than 2^24 pixels or none"};
        }
    }
    return {};
}

}  // namespace

Result<void> checkExrHeaders(std::span<const std::uint8_t> bytes) {
    if (bytes.size() < 8) return Error{"the OpenEXR header is truncated"};
    const std::uint32_t version = littleEndian32(bytes.data() + 4);
    const bool multipart = (version & 0x1000u) != 0;
    const std::size_t longest = (version & 0x400u) != 0 ? 255 : 31;
    std::size_t at = 8;
    for (;;) {
        // One header: attributes up to an empty name.
        bool headerEmpty = true;
        for (;;) {
            if (at >= bytes.size()) return Error{"the OpenEXR header is truncated"};
            if (bytes[at] == 0) {
                ++at;
                break;
            }
            headerEmpty = false;
            const std::size_t nameEnds = nameEnd(bytes, at, bytes.size(), longest);
            if (nameEnds == 0) return Error{"the OpenEXR header is truncated or has a malformed attribute name"};
            const std::string name(reinterpret_cast<const char*>(bytes.data() + at), nameEnds - at);
            const std::size_t typeEnds = nameEnd(bytes, nameEnds + 1, bytes.size(), longest);
            if (typeEnds == 0 || bytes.size() - typeEnds - 1 < 4) {
                return Error{"the OpenEXR header is truncated at attribute '" + name + "'"};
            }
            const std::string type(reinterpret_cast<const char*>(bytes.data() + nameEnds + 1), typeEnds - nameEnds - 1);
            const std::size_t size = littleEndian32(bytes.data() + typeEnds + 1);
            at = typeEnds + 5;
            if (size > bytes.size() - at) {
                return Error{"the OpenEXR attribute '" + name + "' claims " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(bytes.size()) + " of the file"};
            }
            if (!valueMatchesType(bytes, type, at, size)) {
                return Error{"the OpenEXR attribute '" + name + "' is not a well-formed " + type + " of " +
                             std::to_string(size) + " bytes"};
            }
            if ((name == "dataWindow" && type == "box2i") || (name == "tiles" && type == "tiledesc")) {
                if (Result<void> sized = checkSizes(bytes, name, at); !sized) return sized;
            }
            at += size;
        }
        // A single-part file has one header; a multi-part file ends its list of headers with an empty one.
        if (!multipart || headerEmpty) return {};
    }
}

}  // namespace glint
