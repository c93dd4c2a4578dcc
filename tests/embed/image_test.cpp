// Image files and the snapshot comparison as an application's tests use them: writePng, readImage8 and
// compareImages with its summary.
#include <glint/ImageComparison.h>
#include <glint/ImageFile.h>

#include "test_paths.h"

#include <gtest/gtest.h>

#include <string>

namespace glint {
namespace {

// A gradient with a different value in every channel, so that a swapped channel or a flipped row shows.
Rgba8Image gradient(int width, int height, unsigned char alpha) {
    Rgba8Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.at(x, y) = {static_cast<unsigned char>(x * 255 / (width - 1)),
                              static_cast<unsigned char>(y * 255 / (height - 1)),
                              static_cast<unsigned char>((x * 7 + y * 13) % 256), alpha};
        }
    }
    return image;
}

TEST(EmbedImageFile, AWrittenPngReadsBackAsTheSameImage) {
    // An opaque frame is written as RGB, a translucent one as RGBA: both come back exactly.
    for (const int alpha : {255, 128}) {
        const Rgba8Image image = gradient(37, 23, static_cast<unsigned char>(alpha));
        const std::string path = test::outputPath("embed/gradient-" + std::to_string(alpha) + ".png");
        const Result<bool> written = writePng(image, path);
        ASSERT_TRUE(written) << written.error();
        const Result<Rgba8Image> read = readImage8(path);
        ASSERT_TRUE(read) << read.error();
        ASSERT_EQ(read.value().width(), image.width());
        ASSERT_EQ(read.value().height(), image.height());
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                ASSERT_EQ(read.value().at(x, y), image.at(x, y)) << "alpha " << alpha << " at " << x << ", " << y;
            }
        }
    }
}

TEST(EmbedImageFile, AnUnwritablePathIsAnErrorNamingIt) {
    const std::string path = test::outputPath("embed/image-test") + "/no-such-folder/frame.png";
    const Result<bool> written = writePng(gradient(4, 4, 255), path);
    ASSERT_FALSE(written);
    EXPECT_EQ(written.error(), "cannot write PNG '" + path + "'");
    const Result<Rgba8Image> read = readImage8(path);
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error(), "cannot read image '" + path + "': no such file");
}

TEST(EmbedImageComparison, DifferencesWithinTheToleranceMatch) {
    const Rgba8Image expected = gradient(100, 100, 255);
    Rgba8Image actual = expected;
    // Every pixel a little off (0 or 1 in red, mean 0.5), and ten pixels (0.1%) far off.
    for (int y = 0; y < 100; ++y) {
        for (int x = 0; x < 100; ++x) actual.at(x, y).r = static_cast<unsigned char>(actual.at(x, y).r ^ ((x + y) & 1));
    }
    for (int x = 0; x < 10; ++x) actual.at(x, 50).g = static_cast<unsigned char>(actual.at(x, 50).g ^ 0x80);
    const ImageTolerance tolerance;
    const ImageComparison comparison = compareImages(actual, expected, tolerance);
    EXPECT_TRUE(comparison.passed(tolerance)) << comparison.summary(tolerance);
    EXPECT_EQ(comparison.largestDifference, 128);
    EXPECT_DOUBLE_EQ(comparison.failingFraction, 0.001);
    EXPECT_EQ(comparison.summary(tolerance),
              "largest difference 128/255, 0.1000% of pixels over 5/255 (allowed 0.1000%), mean difference "
              "0.500 0.128 0.000 /255 (allowed 0.500)");
}

TEST(EmbedImageComparison, AFailureNamesWhatDiffered) {
    const Rgba8Image expected = gradient(100, 100, 255);
    const ImageTolerance tolerance;

    // Eleven pixels far off: one more than 0.1% of them.
    Rgba8Image spots = expected;
    for (int x = 0; x < 11; ++x) spots.at(x, 50).b = static_cast<unsigned char>(spots.at(x, 50).b ^ 0x40);
    const ImageComparison spotted = compareImages(spots, expected, tolerance);
    EXPECT_FALSE(spotted.passed(tolerance));
    EXPECT_EQ(spotted.summary(tolerance),
              "0.1100% of pixels differ by more than 5/255; largest difference 64/255, 0.1100% of pixels over 5/255 "
              "(allowed 0.1000%), mean difference 0.000 0.000 0.070 /255 (allowed 0.500)");

    // Green one level brighter everywhere but in the last row, where it is 255 already: no pixel over 5/255, yet
    // the image is not the same.
    Rgba8Image greener = expected;
    for (int y = 0; y < 99; ++y) {
        for (int x = 0; x < 100; ++x) greener.at(x, y).g = static_cast<unsigned char>(greener.at(x, y).g + 1);
    }
    const ImageComparison shifted = compareImages(greener, expected, tolerance);
    EXPECT_FALSE(shifted.passed(tolerance));
    EXPECT_EQ(shifted.summary(tolerance),
              "the mean difference of green exceeds 0.500/255; largest difference 1/255, 0.0000% of pixels over "
              "5/255 (allowed 0.1000%), mean difference 0.000 0.990 0.000 /255 (allowed 0.500)");

    const ImageComparison resized = compareImages(gradient(100, 50, 255), expected, tolerance);
    EXPECT_FALSE(resized.passed(tolerance));
    EXPECT_EQ(resized.summary(tolerance), "the sizes differ: 100x50, expected 100x100");
}

}  // namespace
}  // namespace glint
