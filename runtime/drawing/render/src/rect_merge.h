#pragma once
// Merging rectangles of a frame's parts, for UI pixels (float) and window pixels (int) alike.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace glint {

// Replaces any two rectangles less than `gap` apart (0: overlapping) by the one around both, until no two are;
// true when any were merged. A pass drawn inside each of the result then draws no pixel twice. `R` has x, y,
// width and height of one arithmetic type.
template <class R>
bool mergeNearRects(std::vector<R>& rects, decltype(R{}.x) gap) {
    const auto near = [gap](const R& a, const R& b) {
        return a.x - gap < b.x + b.width && b.x < a.x + a.width + gap && a.y - gap < b.y + b.height &&
               b.y < a.y + a.height + gap;
    };
    bool mergedAny = false;
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t a = 0; a < rects.size(); ++a) {
            for (std::size_t b = a + 1; b < rects.size();) {
                if (!near(rects[a], rects[b])) {
                    ++b;
                    continue;
                }
                const auto x0 = std::min(rects[a].x, rects[b].x), y0 = std::min(rects[a].y, rects[b].y);
                const auto x1 = std::max(rects[a].x + rects[a].width, rects[b].x + rects[b].width);
                const auto y1 = std::max(rects[a].y + rects[a].height, rects[b].y + rects[b].height);
                rects[a] = R{x0, y0, x1 - x0, y1 - y0};
                rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(b));
                merged = mergedAny = true;
            }
        }
    }
    return mergedAny;
}

}  // namespace glint
