// <ui scale> drawn: a frame at twice the device pixel ratio is the 1x frame at twice the resolution (the same
// picture, averaged down, within a stated tolerance), and its text is rasterised at the larger size, sharper than
// the 1x frame scaled up.
#include "headless_scene.h"
#include "pixel_stats.h"
#include "test_paths.h"

#include "io/png_image.h"

#include <glint/Color.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace glint {
namespace {

// Measured on llvmpipe, with bounds at about 3x of it: two pixels from any edge (66% of the frame) the 2x frame
// averaged down differs from the 1x frame by 0.365/255 on average and 2/255 at most; the caption's edge energy at 2x
// is 2.89 times that of the 1x frame scaled up (scaled-up text would give about 1; the bound is half way from 1).
constexpr double kMeanAwayBound = 1.0;
constexpr int kLargestAwayBound = 6;
constexpr double kSharpnessRatioBound = 1.95;

constexpr const char* kPanel = R"(<ui width="180" height="90" background="#101418" bloom="0" legibility-guard="false">
  <column padding="12" spacing="8">
    <row spacing="8">
      <button id="go" text="Go" material="chrome" width="64" height="32"/>
      <toggle id="loop" checked="true" width="52" height="26"/>
    </row>
    <label id="caption" text="Crisp at 2x" font-size="20" color="#ffffff"/>
  </column>
</ui>)";

Rgba8Image render(PixelSize uiSize, float ratio) {
    const PixelSize size{static_cast<int>(std::lround(static_cast<float>(uiSize.width) * ratio)),
                         static_cast<int>(std::lround(static_cast<float>(uiSize.height) * ratio))};
    HeadlessScene scene = test::openHeadlessScene(kPanel, "scale.xml", size, Lighting::Builder().reflectionWidth(64), ratio);
    return test::drawOnce(scene);
}

void save(const Rgba8Image& image, const char* name) {
    EXPECT_TRUE(writePng(image, test::outputPath(std::string("ui_scale/") + name)));
}

// Each 2x2 block of `image` averaged in linear light, as light from four pixels reaches the eye: a 2x frame brought
// to the 1x grid.
Rgba8Image halved(const Rgba8Image& image) {
    Rgba8Image out(image.width() / 2, image.height() / 2);
    const auto encode = [](float linear) {
        return static_cast<std::uint8_t>(std::lround(255.0f * linearToSrgb(linear)));
    };
    for (int y = 0; y < out.height(); ++y) {
        for (int x = 0; x < out.width(); ++x) {
            glm::vec3 sum(0.0f);
            for (int dy = 0; dy < 2; ++dy) {
                for (int dx = 0; dx < 2; ++dx) {
                    const Rgba8& p = image.at(2 * x + dx, 2 * y + dy);
                    sum += srgbToLinear(glm::vec3(p.r, p.g, p.b) / 255.0f);
                }
            }
            out.at(x, y) = Rgba8{encode(sum.r / 4), encode(sum.g / 4), encode(sum.b / 4), 255};
        }
    }
    return out;
}

// `image` at twice its size by bilinear interpolation between pixel centres: what scaling the 1x frame up gives.
Rgba8Image doubled(const Rgba8Image& image) {
    Rgba8Image out(2 * image.width(), 2 * image.height());
    const auto channel = [&image](float fx, float fy, int c) {
        const int x0 = std::clamp(static_cast<int>(std::floor(fx)), 0, image.width() - 1);
        const int y0 = std::clamp(static_cast<int>(std::floor(fy)), 0, image.height() - 1);
        const int x1 = std::min(x0 + 1, image.width() - 1), y1 = std::min(y0 + 1, image.height() - 1);
        const float tx = std::clamp(fx - static_cast<float>(x0), 0.0f, 1.0f), ty = std::clamp(fy - static_cast<float>(y0), 0.0f, 1.0f);
        const auto at = [&](int x, int y) { return static_cast<float>((&image.at(x, y).r)[c]); };
        return (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x1, y0)) + ty * ((1 - tx) * at(x0, y1) + tx * at(x1, y1));
    };
    for (int y = 0; y < out.height(); ++y) {
        for (int x = 0; x < out.width(); ++x) {
            const float fx = (static_cast<float>(x) + 0.5f) / 2.0f - 0.5f, fy = (static_cast<float>(y) + 0.5f) / 2.0f - 0.5f;
            Rgba8& p = out.at(x, y);
            p.r = static_cast<std::uint8_t>(std::lround(channel(fx, fy, 0)));
            p.g = static_cast<std::uint8_t>(std::lround(channel(fx, fy, 1)));
            p.b = static_cast<std::uint8_t>(std::lround(channel(fx, fy, 2)));
            p.a = 255;
        }
    }
    return out;
}

// Edge sharpness: the mean squared step of luma between neighbours, across and down. An edge of contrast C spread
// over n pixels gives n (C/n)^2 = C^2/n, so a frame that draws its edges half as wide scores twice as high.
double edgeEnergy(const Rgba8Image& image, int x0, int y0, int x1, int y1) {
    double sum = 0.0;
    int count = 0;
    for (int y = y0; y < y1 - 1; ++y) {
        for (int x = x0; x < x1 - 1; ++x) {
            const double here = test::luma(image.at(x, y));
            const double across = test::luma(image.at(x + 1, y)) - here, down = test::luma(image.at(x, y + 1)) - here;
            sum += across * across + down * down;
            ++count;
        }
    }
    return sum / count;
}

// Whether the 5x5 neighbourhood of (x, y) spans under 16/255 of luma: two pixels from any edge, where a frame drawn
// at either resolution shades the same surface. Edges themselves differ by design: each frame antialiases over one
// of its own pixels, so the 2x edge, averaged down, is half as soft; and each frame puts a text's baseline on a
// whole pixel of its own, so the 1x caption may sit up to a pixel from where the 2x frame draws it.
bool awayFromEdges(const Rgba8Image& image, int x, int y) {
    double low = 255.0, high = 0.0;
    for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
            const double l = test::luma(image.at(std::clamp(x + dx, 0, image.width() - 1),
                                                 std::clamp(y + dy, 0, image.height() - 1)));
            low = std::min(low, l);
            high = std::max(high, l);
        }
    }
    return high - low < 16.0;
}

TEST(UiScaleRender, A2xFrameAveragedDownIsThe1xFrame) {
    const Rgba8Image one = render({180, 90}, 1.0f), two = render({180, 90}, 2.0f);
    ASSERT_EQ(one.width(), 180);
    ASSERT_EQ(two.width(), 360);
    ASSERT_EQ(two.height(), 180);
    save(one, "1x.png");
    save(two, "2x.png");
    const Rgba8Image down = halved(two);
    Rgba8Image amplified(one.width(), one.height());  // the difference 8x, to look at
    double sum = 0.0, sumAway = 0.0;
    int away = 0, largestAway = 0;
    for (int y = 0; y < one.height(); ++y) {
        for (int x = 0; x < one.width(); ++x) {
            const Rgba8 &a = one.at(x, y), &b = down.at(x, y);
            const int d[3] = {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)};
            const double mean = (d[0] + d[1] + d[2]) / 3.0;
            sum += mean;
            if (awayFromEdges(one, x, y) && awayFromEdges(down, x, y)) {
                sumAway += mean;
                largestAway = std::max({largestAway, d[0], d[1], d[2]});
                ++away;
            }
            const auto eightfold = [](int v) { return static_cast<std::uint8_t>(std::min(8 * v, 255)); };
            amplified.at(x, y) = Rgba8{eightfold(d[0]), eightfold(d[1]), eightfold(d[2]), 255};
        }
    }
    save(amplified, "2x-averaged-down-against-1x.diff.png");
    const double meanAway = sumAway / away, share = static_cast<double>(away) / (one.width() * one.height());
    std::printf("2x averaged down against 1x: mean difference %.3f/255 over the frame; away from edges (%.0f%% of it) "
                "mean %.3f/255, largest %d/255\n",
                sum / (one.width() * one.height()), 100.0 * share, meanAway, largestAway);
    EXPECT_GT(share, 0.5) << "most of the frame is away from edges";
    EXPECT_LT(meanAway, kMeanAwayBound);
    EXPECT_LE(largestAway, kLargestAwayBound);
}

TEST(UiScaleRender, TextAt2xIsRasterisedAtTheLargerSizeNotScaledUp) {
    const Rgba8Image one = render({180, 90}, 1.0f), two = render({180, 90}, 2.0f);
    ASSERT_FALSE(one.empty());
    ASSERT_FALSE(two.empty());
    const Rgba8Image upscaled = doubled(one);
    save(upscaled, "1x-scaled-up.png");
    // The caption's line, in 2x pixels: the column's third row, below the 32-unit row.
    const int x0 = 2 * 12, y0 = 2 * (12 + 32 + 8), x1 = 2 * 150, y1 = 2 * (12 + 32 + 8 + 26);
    const double crisp = edgeEnergy(two, x0, y0, x1, y1), scaled = edgeEnergy(upscaled, x0, y0, x1, y1);
    const test::RegionStats ink = test::regionStats(two, x0, y0, x1, y1);
    std::printf("caption edge energy: 2x %.1f, 1x scaled up %.1f (ratio %.2f); luma %.0f..%.0f\n", crisp, scaled,
                crisp / scaled, ink.minLuma, ink.maxLuma);
    EXPECT_GT(ink.maxLuma, 200.0) << "the region holds the caption";
    EXPECT_GT(crisp / scaled, kSharpnessRatioBound);
}

}  // namespace
}  // namespace glint
