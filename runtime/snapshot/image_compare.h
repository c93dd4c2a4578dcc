#pragma once
// Comparison of a rendered image with its golden by two numbers (CONVENTIONS.md): the largest per-channel
// difference a pixel may have, and the fraction of pixels allowed to exceed it.
#include <glint/Image.h>

namespace glint {

struct ImageTolerance {
    int maxChannelDifference = 5;       // of 255
    double maxFailingFraction = 0.001;  // 0.1% of the pixels
};

struct ImageComparison {
    bool sameSize = false;
    int largestDifference = 0;    // over all pixels and channels
    double failingFraction = 0;   // pixels whose difference exceeds the tolerance
    Rgba8Image diff;              // |actual - expected| amplified 8x, failing pixels marked in magenta
    bool passed(const ImageTolerance& tolerance) const {
        return sameSize && failingFraction <= tolerance.maxFailingFraction;
    }
};

ImageComparison compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const ImageTolerance& tolerance);

}  // namespace glint
