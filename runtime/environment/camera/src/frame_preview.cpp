#include "camera/frame_preview.h"

#include <algorithm>

namespace glint::camera {
namespace {

void addPreview(const RawFrame& frame, int maxWidth, std::vector<Rgba8Image>& out) {
    if (frame.width <= 0 || frame.height <= 0) return;
    const int step = std::max(1, (frame.width + maxWidth - 1) / maxWidth);
    Rgba8Image preview(frame.width / step, frame.height / step);
    if (preview.width() <= 0 || preview.height() <= 0 || !decodeFrame(frame, preview.view(), step)) return;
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
