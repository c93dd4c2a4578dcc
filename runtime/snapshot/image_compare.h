#pragma once
// Comparison of a rendered image with its golden by three numbers: the largest per-channel difference a pixel
// may have, the fraction of pixels allowed to exceed it (CONVENTIONS.md), and the largest mean difference of a
// channel over the image, which catches a small change everywhere that no single pixel shows.
#include <glint/Image.h>

#include <array>

namespace glint {

struct ImageTolerance {
    int maxChannelDifference = 5;       // of 255
    double maxFailingFraction = 0.001;  // 0.1% of the pixels
    double maxMeanDifference = 0.5;     // of 255, mean |actual - expected| of each of red, green and blue
};

struct ImageComparison {
    bool sameSize = false;
    int largestDifference = 0;              // over all pixels and channels
    double failingFraction = 0;             // pixels whose difference exceeds the tolerance
    std::array<double, 3> meanDifference{}; // of 255, per channel (red, green, blue) over every pixel
    Rgba8Image diff;                        // |actual - expected| amplified 8x, failing pixels marked in magenta
    double largestMeanDifference() const;
    bool passed(const ImageTolerance& tolerance) const;
};

ImageComparison compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const ImageTolerance& tolerance);

}  // namespace glint
