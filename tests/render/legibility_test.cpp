// The legibility guard against WCAG 2's contrast ratio, measured on the 8-bit frame: a label whose tone alone can
// reach 4.5:1 against what is behind it is drawn in that tone and nothing else; one whose cannot (white on pale
// grey, black on dark grey) keeps its colour and gets a soft backing that follows its glyphs, bringing the pixels
// beside its strokes to 4.5:1 while the space between its letters stays as it was (no pill); one with enough
// contrast is left alone, and legibility-guard="false" on the label, like the <ui> setting, turns it all off.
#include <glint/Renderer.h>

#include "snapshot/snapshot.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

namespace glint {
namespace {

constexpr int kWidth = 240, kHeight = 60;

double decodeSrgb(int code) {
    const double c = code / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double luminance(Rgba8 p) { return 0.2126 * decodeSrgb(p.r) + 0.7152 * decodeSrgb(p.g) + 0.0722 * decodeSrgb(p.b); }

double contrast(double a, double b) { return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05); }

enum class Guard { On, OffInUi, OffOnLabel };

// A frame of one label, "I      I" (the spaces leave its middle free of glyphs), `color` on `background`.
Rgba8Image frameOf(const std::string& name, const std::string& background, const std::string& color, Guard guard) {
    const std::string path = test::outputPath("legibility/" + name + ".xml");
    std::ofstream(path) << "<ui width=\"" << kWidth << "\" height=\"" << kHeight << "\" background=\"" << background
                        << "\" bloom=\"0\" dither=\"false\" legibility-guard=\""
                        << (guard == Guard::OffInUi ? "false" : "true")
                        << "\"><stack width=\"fill\" height=\"fill\" align=\"center\"><label text=\"I      I\" "
                           "font-size=\"28\" color=\""
                        << color << "\"" << (guard == Guard::OffOnLabel ? " legibility-guard=\"false\"" : "")
                        << "/></stack></ui>";
    SnapshotRequest request;
    request.uiPath = path;
    HeadlessScene scene = openHeadlessScene(request);
    EXPECT_TRUE(scene.ready()) << scene.error;
    if (!scene.ready()) return {};
    EXPECT_TRUE(scene.renderer->render(*scene.ui, *scene.lighting));
    return scene.renderer->readPixels();
}

int largestDifference(const Rgba8Image& a, const Rgba8Image& b) {
    int largest = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            largest = std::max({largest, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        }
    }
    return largest;
}

// The glyphs as the unguarded frame draws them: every pixel that differs from its background.
std::vector<bool> glyphMask(const Rgba8Image& plain) {
    const Rgba8 ground = plain.at(2, 2);
    std::vector<bool> mask(static_cast<std::size_t>(kWidth) * kHeight);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const Rgba8 p = plain.at(x, y);
            mask[static_cast<std::size_t>(y) * kWidth + x] =
                std::max({std::abs(p.r - ground.r), std::abs(p.g - ground.g), std::abs(p.b - ground.b)}) > 2;
        }
    }
    return mask;
}

// The mean luminance of `frame` over the pixels `take` picks by their distance (in pixels, the larger of the two
// axes) from the nearest glyph pixel of `mask`: 0 on a glyph.
double meanLuminance(const Rgba8Image& frame, const std::vector<bool>& mask, const std::function<bool(int)>& take) {
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            int nearest = 99;
            for (int dy = -6; dy <= 6; ++dy) {
                for (int dx = -6; dx <= 6; ++dx) {
                    const int u = x + dx, v = y + dy;
                    if (u < 0 || v < 0 || u >= kWidth || v >= kHeight) continue;
                    if (!mask[static_cast<std::size_t>(v) * kWidth + u]) continue;
                    nearest = std::min(nearest, std::max(std::abs(dx), std::abs(dy)));
                }
            }
            if (!take(nearest)) continue;
            sum += luminance(frame.at(x, y));
            ++count;
        }
    }
    return count ? sum / count : 0.0;
}

// The middle of the frame, between the label's letters: further from them than the backing reaches.
double middleLuminance(const Rgba8Image& frame) {
    double sum = 0.0;
    int count = 0;
    for (int y = kHeight / 2 - 2; y <= kHeight / 2 + 2; ++y) {
        for (int x = kWidth / 2 - 10; x <= kWidth / 2 + 10; ++x) {
            sum += luminance(frame.at(x, y));
            ++count;
        }
    }
    return sum / count;
}

struct Case {
    const char* name;
    const char* background;
    const char* color;
    double textLuminance;
};

TEST(LegibilityGuard, BacksTextWhoseToneCannotReachFourAndAHalfToOneBesideItsStrokesOnly) {
    // White on light grey cannot get lighter: a shadow follows its glyphs. Black on dark grey cannot get darker: a
    // pale glow does.
    for (const Case c : {Case{"white-on-grey", "#c8c8c8", "#ffffff", 1.0}, Case{"black-on-grey", "#3a3a3a", "#000000", 0.0}}) {
        const Rgba8Image guarded = frameOf(std::string(c.name) + "-guarded", c.background, c.color, Guard::On);
        const Rgba8Image plain = frameOf(std::string(c.name) + "-plain", c.background, c.color, Guard::OffInUi);
        ASSERT_FALSE(guarded.empty() || plain.empty());
        const std::vector<bool> glyphs = glyphMask(plain);
        const auto beside = [](int distance) { return distance >= 1 && distance <= 2; };
        const double before = contrast(c.textLuminance, meanLuminance(plain, glyphs, beside));
        const double after = contrast(c.textLuminance, meanLuminance(guarded, glyphs, beside));
        std::printf("%s: contrast beside the strokes %.2f:1 without the guard, %.2f:1 with it (target 4.5:1); "
                    "between the letters %.4f and %.4f luminance\n",
                    c.name, before, after, middleLuminance(plain), middleLuminance(guarded));
        EXPECT_LT(before, 4.5);
        // Within two pixels of a stroke the backing is full; the antialiased edge pixels there pull the mean a
        // little towards the text.
        EXPECT_GT(after, 4.2) << c.name;
        EXPECT_LT(after, 4.7) << c.name;
        EXPECT_EQ(middleLuminance(guarded), middleLuminance(plain)) << c.name << ": the backing reaches between the letters";
    }
}

TEST(LegibilityGuard, MovesTheTextsToneWhereThatAloneReachesFourAndAHalfToOne) {
    // #9a9a9a on #3a3a3a is 4.07:1; lighter grey reaches 4.5:1, so no backing is drawn.
    const Rgba8Image guarded = frameOf("grey-on-dark-guarded", "#3a3a3a", "#9a9a9a", Guard::On);
    const Rgba8Image plain = frameOf("grey-on-dark-plain", "#3a3a3a", "#9a9a9a", Guard::OffInUi);
    ASSERT_FALSE(guarded.empty() || plain.empty());
    const std::vector<bool> glyphs = glyphMask(plain);
    const double ground = middleLuminance(plain);
    // The strokes' cores: pixels two and more inside a glyph, which the antialiased edge does not reach.
    std::vector<bool> cores(glyphs.size());
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const Rgba8 p = plain.at(x, y);
            cores[static_cast<std::size_t>(y) * kWidth + x] = p.r == 0x9a && p.g == 0x9a && p.b == 0x9a;
        }
    }
    const auto onCore = [](int distance) { return distance == 0; };
    const double before = contrast(meanLuminance(plain, cores, onCore), ground);
    const double after = contrast(meanLuminance(guarded, cores, onCore), ground);
    // No backing: beside the glyphs the frame is as it was (their antialiased edges, which the new tone lightens,
    // are part of the mask).
    const auto beside = [](int distance) { return distance >= 1; };
    std::printf("grey on #3a3a3a: the strokes' contrast %.2f:1 as written, %.2f:1 toned (target 4.5:1); beside "
                "them %.5f and %.5f luminance\n",
                before, after, meanLuminance(plain, glyphs, beside), meanLuminance(guarded, glyphs, beside));
    EXPECT_LT(before, 4.5);
    EXPECT_NEAR(after, 4.5, 0.1);  // 8-bit output rounds the tone by up to half a code
    EXPECT_EQ(meanLuminance(guarded, glyphs, beside), meanLuminance(plain, glyphs, beside));
}

TEST(LegibilityGuard, LeavesALabelWithEnoughContrastAloneAndOneThatOptsOut) {
    const Rgba8Image guarded = frameOf("white-on-dark-guarded", "#202020", "#ffffff", Guard::On);
    const Rgba8Image plain = frameOf("white-on-dark-plain", "#202020", "#ffffff", Guard::OffInUi);
    ASSERT_FALSE(guarded.empty() || plain.empty());
    std::printf("white on #202020 (contrast %.1f:1): largest difference with and without the guard %d/255\n",
                contrast(1.0, middleLuminance(plain)), largestDifference(guarded, plain));
    EXPECT_EQ(largestDifference(guarded, plain), 0);

    const Rgba8Image optedOut = frameOf("white-on-grey-opted-out", "#c8c8c8", "#ffffff", Guard::OffOnLabel);
    const Rgba8Image unguarded = frameOf("white-on-grey-unguarded", "#c8c8c8", "#ffffff", Guard::OffInUi);
    const Rgba8Image backed = frameOf("white-on-grey-backed", "#c8c8c8", "#ffffff", Guard::On);
    ASSERT_FALSE(optedOut.empty() || unguarded.empty() || backed.empty());
    std::printf("white on #c8c8c8 with legibility-guard=\"false\" on the label: largest difference from the unguarded "
                "frame %d/255, from the guarded %d/255\n",
                largestDifference(optedOut, unguarded), largestDifference(optedOut, backed));
    EXPECT_EQ(largestDifference(optedOut, unguarded), 0);
    EXPECT_GT(largestDifference(optedOut, backed), 50);
}

}  // namespace
}  // namespace glint
