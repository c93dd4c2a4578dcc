#include <glint/ImageComparison.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace glint {

double ImageComparison::largestMeanDifference() const {
    return *std::max_element(meanDifference.begin(), meanDifference.end());
}

bool ImageComparison::passed(const ImageTolerance& tolerance) const {
    return sameSize && failingFraction <= tolerance.maxFailingFraction &&
           largestMeanDifference() <= tolerance.maxMeanDifference;
}

std::string ImageComparison::summary(const ImageTolerance& tolerance) const {
    char text[400];
    if (!sameSize) {
        std::snprintf(text, sizeof text, "the sizes differ: %dx%d, expected %dx%d", actualWidth, actualHeight,
                      expectedWidth, expectedHeight);
        return text;
    }
    std::string failed;
    if (failingFraction > tolerance.maxFailingFraction) {
        std::snprintf(text, sizeof text, "%.4f%% of pixels differ by more than %d/255; ", 100.0 * failingFraction,
                      tolerance.maxChannelDifference);
        failed += text;
    }
    constexpr const char* kChannels[] = {"red", "green", "blue"};
    for (int c = 0; c < 3; ++c) {
        if (meanDifference[c] <= tolerance.maxMeanDifference) continue;
        std::snprintf(text, sizeof text, "the mean difference of %s exceeds %.3f/255; ", kChannels[c],
                      tolerance.maxMeanDifference);
        failed += text;
    }
    std::snprintf(text, sizeof text,
                  "largest difference %d/255, %.4f%% of pixels over %d/255 (allowed %.4f%%), mean difference "
                  "%.3f %.3f %.3f /255 (allowed %.3f)",
                  largestDifference, 100.0 * failingFraction, tolerance.maxChannelDifference,
                  100.0 * tolerance.maxFailingFraction, meanDifference[0], meanDifference[1], meanDifference[2],
                  tolerance.maxMeanDifference);
    return failed + text;
}

ImageComparison compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const ImageTolerance& tolerance) {
    ImageComparison comparison;
    comparison.actualWidth = actual.width();
    comparison.actualHeight = actual.height();
    comparison.expectedWidth = expected.width();
    comparison.expectedHeight = expected.height();
    comparison.sameSize = actual.width() == expected.width() && actual.height() == expected.height();
    if (!comparison.sameSize) return comparison;
    comparison.diff = Rgba8Image(actual.width(), actual.height());
    long failing = 0;
    std::array<long, 3> differenceSums{};
    for (int y = 0; y < actual.height(); ++y) {
        for (int x = 0; x < actual.width(); ++x) {
            const Rgba8 &a = actual.at(x, y), &e = expected.at(x, y);
            const int dr = std::abs(a.r - e.r), dg = std::abs(a.g - e.g), db = std::abs(a.b - e.b);
            differenceSums[0] += dr;
            differenceSums[1] += dg;
            differenceSums[2] += db;
            const int largest = std::max({dr, dg, db});
            comparison.largestDifference = std::max(comparison.largestDifference, largest);
            auto amplify = [](int d) { return static_cast<unsigned char>(std::min(d * 8, 255)); };
            if (largest > tolerance.maxChannelDifference) {
                ++failing;
                comparison.diff.at(x, y) = {255, 0, 255, 255};
            } else {
                comparison.diff.at(x, y) = {amplify(dr), amplify(dg), amplify(db), 255};
            }
        }
    }
    const double pixels = static_cast<double>(actual.width()) * static_cast<double>(actual.height());
    comparison.failingFraction = static_cast<double>(failing) / pixels;
    for (int c = 0; c < 3; ++c) comparison.meanDifference[c] = static_cast<double>(differenceSums[c]) / pixels;
    return comparison;
}

}  // namespace glint
