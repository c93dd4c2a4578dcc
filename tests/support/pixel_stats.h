#pragma once
// Measurements of rendered 8-bit images, so that render tests assert on what a person would see.
#include <glint/Image.h>

#include <algorithm>
#include <cmath>

namespace glint::test {

struct RegionStats {
    double meanRed = 0, meanGreen = 0, meanBlue = 0;
    double meanLuma = 0, lumaStdDev = 0, minLuma = 255, maxLuma = 0;
};

inline double luma(const Rgba8& p) { return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b; }

// Statistics over the pixels of [x0, x1) x [y0, y1).
inline RegionStats regionStats(const Rgba8Image& image, int x0, int y0, int x1, int y1) {
    RegionStats stats;
    double sum = 0, sumSquares = 0;
    int count = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const Rgba8& p = image.at(x, y);
            const double l = luma(p);
            stats.meanRed += p.r;
            stats.meanGreen += p.g;
            stats.meanBlue += p.b;
            sum += l;
            sumSquares += l * l;
            stats.minLuma = std::min(stats.minLuma, l);
            stats.maxLuma = std::max(stats.maxLuma, l);
            ++count;
        }
    }
    if (count == 0) return stats;
    stats.meanRed /= count;
    stats.meanGreen /= count;
    stats.meanBlue /= count;
    stats.meanLuma = sum / count;
    stats.lumaStdDev = std::sqrt(std::max(sumSquares / count - stats.meanLuma * stats.meanLuma, 0.0));
    return stats;
}

// The largest per-channel difference between two images of the same size.
inline int maxChannelDifference(const Rgba8Image& a, const Rgba8Image& b) {
    int largest = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const Rgba8 &p = a.at(x, y), &q = b.at(x, y);
            largest = std::max({largest, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        }
    }
    return largest;
}

}  // namespace glint::test
