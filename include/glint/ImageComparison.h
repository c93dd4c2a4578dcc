#pragma once
// Comparison of an image with the one it should match (a rendered frame and its golden) by three numbers: the
// largest per-channel difference a pixel may have, the fraction of pixels allowed to exceed it (CONVENTIONS.md),
// and the largest mean difference of a channel over the image, which catches a small change everywhere that no
// single pixel shows. The snapshot tests compare with it, and an application's tests can too.
#include <glint/Export.h>
#include <glint/Image.h>

#include <array>
#include <string>

namespace glint {

struct ImageTolerance {
    int maxChannelDifference = 5;       // of 255
    double maxFailingFraction = 0.001;  // 0.1% of the pixels
    double maxMeanDifference = 0.5;     // of 255, mean |actual - expected| of each of red, green and blue
};

struct GLINT_API ImageComparison {
    int actualWidth = 0, actualHeight = 0, expectedWidth = 0, expectedHeight = 0;
    bool sameSize = false;                   // nothing below is measured when the sizes differ
    int largestDifference = 0;               // over all pixels and channels
    double failingFraction = 0;              // pixels whose difference exceeds the tolerance
    std::array<double, 3> meanDifference{};  // of 255, per channel (red, green, blue) over every pixel
    Rgba8Image diff;                         // |actual - expected| amplified 8x, failing pixels marked in magenta
    double largestMeanDifference() const;
    bool passed(const ImageTolerance& tolerance) const;
    // One line for a test's output: what failed first, if anything ("the sizes differ: ...", "0.1200% of pixels
    // differ by more than 5/255; ", "the mean difference of green exceeds 0.500/255; "), then every number beside
    // its bound.
    std::string summary(const ImageTolerance& tolerance) const;
};

// Alpha is not compared: Glint's frames are opaque.
GLINT_API ImageComparison compareImages(const Rgba8Image& actual, const Rgba8Image& expected,
                                        const ImageTolerance& tolerance);

}  // namespace glint
