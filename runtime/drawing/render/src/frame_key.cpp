#include "frame_key.h"

#include "command_bounds.h"

#include <algorithm>
#include <cmath>

namespace glint {

gl::WindowRect toWindow(Rect r, float margin, PixelSize size) {
    const int x0 = std::max(0, static_cast<int>(std::floor(r.x - margin)));
    const int x1 = std::min(size.width, static_cast<int>(std::ceil(r.x + r.width + margin)));
    const int top = std::max(0, static_cast<int>(std::floor(r.y - margin)));
    const int bottom = std::min(size.height, static_cast<int>(std::ceil(r.y + r.height + margin)));
    return {x0, size.height - bottom, std::max(x1 - x0, 0), std::max(bottom - top, 0)};
}

gl::WindowRect intersect(const gl::WindowRect& a, const gl::WindowRect& b) {
    const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const int x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
    return {x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
}

long areaOf(const std::vector<gl::WindowRect>& parts) {
    long area = 0;
    for (const gl::WindowRect& part : parts) area += static_cast<long>(part.width) * part.height;
    return area;
}

std::optional<std::vector<gl::WindowRect>> partsToRedraw(const FrameKey& before, const std::vector<Rect>& beforeReaches,
                                                         const FrameKey& now, const std::vector<Rect>& nowReaches,
                                                         bool overlayImage) {
    // Overlays are not in the draw list: no part would account for what they cover and read.
    if (!(before.frame.settings == now.frame.settings) || !(before.renderer == now.renderer) ||
        !now.renderer.overlayLines.empty() || overlayImage) {
        return std::nullopt;
    }
    const std::optional<std::vector<Rect>> regions =
        changedRegions(before.frame.commands, beforeReaches, now.frame.commands, nowReaches,
                       now.frame.settings.display.legibilityGuard);
    if (!regions) return std::nullopt;
    const PixelSize size = now.frame.settings.size;
    std::vector<gl::WindowRect> parts;
    for (const Rect& region : *regions) {
        const gl::WindowRect w = toWindow(region, 0.0f, size);
        if (w.width > 0 && w.height > 0) parts.push_back(w);  // else off the frame
    }
    if (2 * areaOf(parts) > static_cast<long>(size.width) * size.height) return std::nullopt;
    return parts;
}

}  // namespace glint
