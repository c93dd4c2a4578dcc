#include "camera/frame_preview.h"

#include <algorithm>
#include <cstdint>

namespace glint::camera {
namespace {

void addPreview(const RawFrame& frame, int maxWidth, std::vector<Rgba8Image>& out) {
    if (frame.width <= 0 || frame.height <= 0) return;
    const int step = std::max(1, (frame.width + maxWidth - 1) / maxWidth);
    const int width = frame.width / step, height = std::max(1, frame.height / step);
    if (width <= 0) return;
    std::vector<std::uint32_t> pixels;
    pixels.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            pixels.push_back(static_cast<std::uint32_t>(y * step) * static_cast<std::uint32_t>(frame.width) +
                             static_cast<std::uint32_t>(x * step));
        }
    }
    Rgba8Image preview(width, height), scratch;
    if (!decodePixels(frame, frame.width, frame.height, pixels, preview.data(), scratch)) return;
    out.push_back(std::move(preview));
}

}  // namespace

std::vector<Rgba8Image> previewFrames(const RigFrames& frames, int maxWidth) {
    std::vector<Rgba8Image> previews;
    for (const RawFrame& frame : frames.front) addPreview(frame, maxWidth, previews);
    for (const RawFrame& frame : frames.back) addPreview(frame, maxWidth, previews);
    return previews;
}

}  // namespace glint::camera
