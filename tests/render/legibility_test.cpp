// The legibility guard against WCAG 2's contrast ratio: a label whose colour is too close to what is behind it
// gets a backing that brings the contrast to 4.5:1, measured on the 8-bit frame between its letters; one with
// enough contrast gets none; and the setting turns it off.
#include <glint/Renderer.h>

#include "snapshot/snapshot.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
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

// A frame of one label, "I      I" (the spaces leave its middle free of glyphs), `color` on `background`.
Rgba8Image frameOf(const std::string& name, const std::string& background, const std::string& color, bool guard) {
    const std::string path = test::outputPath("legibility/" + name + ".xml");
    std::ofstream(path) << "<ui width=\"" << kWidth << "\" height=\"" << kHeight << "\" background=\"" << background
                        << "\" bloom=\"0\" dither=\"false\" legibility-guard=\"" << (guard ? "true" : "false")
                        << "\"><stack width=\"fill\" height=\"fill\" align=\"center\"><label text=\"I      I\" "
                           "font-size=\"28\" color=\""
                        << color << "\"/></stack></ui>";
    SnapshotRequest request;
    request.uiPath = path;
    HeadlessScene scene = openHeadlessScene(request);
    EXPECT_TRUE(scene.ready()) << scene.error;
    if (!scene.ready()) return {};
    EXPECT_TRUE(scene.renderer->render(*scene.ui, *scene.lighting));
    return scene.renderer->readPixels();
}

// The mean luminance of the frame's middle: between the label's letters, inside its backing.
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

TEST(LegibilityGuard, BringsALabelTooCloseToWhatIsBehindItToFourAndAHalfToOne) {
    // White on light grey wants a dark backing; black on dark grey a light one.
    for (const Case c : {Case{"white-on-grey", "#c8c8c8", "#ffffff", 1.0}, Case{"black-on-grey", "#3a3a3a", "#000000", 0.0}}) {
        const Rgba8Image guarded = frameOf(std::string(c.name) + "-guarded", c.background, c.color, true);
        const Rgba8Image plain = frameOf(std::string(c.name) + "-plain", c.background, c.color, false);
        ASSERT_FALSE(guarded.empty() || plain.empty());
        const double before = contrast(c.textLuminance, middleLuminance(plain));
        const double after = contrast(c.textLuminance, middleLuminance(guarded));
        std::printf("%s: contrast %.2f:1 without the guard, %.2f:1 with it (target 4.5:1)\n", c.name, before, after);
        EXPECT_LT(before, 4.5);
        // 8-bit output rounds the backing's luminance by up to half a code: about 0.05 of the ratio here.
        EXPECT_NEAR(after, 4.5, 0.1) << c.name;
    }
}

TEST(LegibilityGuard, LeavesALabelWithEnoughContrastAlone) {
    const Rgba8Image guarded = frameOf("white-on-dark-guarded", "#202020", "#ffffff", true);
    const Rgba8Image plain = frameOf("white-on-dark-plain", "#202020", "#ffffff", false);
    ASSERT_FALSE(guarded.empty() || plain.empty());
    int largest = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const Rgba8 a = guarded.at(x, y), b = plain.at(x, y);
            largest = std::max({largest, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
        }
    }
    std::printf("white on #202020 (contrast %.1f:1): largest difference with and without the guard %d/255\n",
                contrast(1.0, middleLuminance(plain)), largest);
    EXPECT_EQ(largest, 0);
}

}  // namespace
}  // namespace glint
