// Reduced transparency: every glass, frosted or lensing, becomes an opaque lit plate, from markup
// (<ui reduce-transparency>) or from C++ (Ui::setReduceTransparency), and white text on it keeps 4.5:1; tinted glass
// (variant="tinted") becomes a plate of its tint.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "pixel_stats.h"
#include "test_paths.h"

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace glint {
namespace {

// A frosted and a lensing panel, each over a plastic square of `behind`'s colour.
std::string panelsMarkup(const std::string& behind, bool reduce) {
    const std::string square = "<button material=\"plastic\" tint=\"" + behind +
                               "\" width=\"100\" height=\"100\" corner-radius=\"0\" bevel=\"flat\" curvature=\"0\"/>";
    return std::string("<ui width=\"280\" height=\"140\" bloom=\"0\" dither=\"false\" legibility-guard=\"false\"") +
           (reduce ? " reduce-transparency=\"true\"" : "") +
           ">\n  <row width=\"fill\" height=\"fill\" padding=\"20\" spacing=\"40\">\n"
           "    <stack width=\"100\" height=\"100\" align=\"center\">" + square +
           "<glass-panel width=\"100\" height=\"100\"/></stack>\n"
           "    <stack width=\"100\" height=\"100\" align=\"center\">" + square +
           "<glass-panel material=\"liquid-glass\" width=\"100\" height=\"100\"/></stack>\n  </row>\n</ui>\n";
}

Rgba8Image render(const std::string& markup, bool reduceFromCode = false) {
    HeadlessScene scene = test::openHeadlessScene(markup, "panels.xml");
    if (!scene.ready()) return {};
    if (reduceFromCode) scene.ui->setReduceTransparency(true);
    return test::drawOnce(scene);
}

struct Panel {
    const char* name;
    int x0;
};
const Panel kPanels[] = {{"frosted", 20}, {"lensing", 160}};

TEST(ReduceTransparency, EveryGlassBecomesAnOpaquePlateThatHidesWhatIsBehind) {
    const Rgba8Image red = render(panelsMarkup("#e0523f", true)), blue = render(panelsMarkup("#3f6ee0", true));
    const Rgba8Image seeThroughRed = render(panelsMarkup("#e0523f", false));
    const Rgba8Image seeThroughBlue = render(panelsMarkup("#3f6ee0", false));
    ASSERT_FALSE(red.empty() || blue.empty() || seeThroughRed.empty() || seeThroughBlue.empty());
    writePng(red, test::outputPath("render/reduce-transparency.png"));
    for (const Panel& panel : kPanels) {
        // Inside the panels' rims, clear of their antialiased edges.
        const int x0 = panel.x0 + 30, x1 = panel.x0 + 70, y0 = 50, y1 = 90;
        const test::RegionStats plateRed = test::regionStats(red, x0, y0, x1, y1);
        const test::RegionStats plateBlue = test::regionStats(blue, x0, y0, x1, y1);
        const test::RegionStats glassRed = test::regionStats(seeThroughRed, x0, y0, x1, y1);
        const test::RegionStats glassBlue = test::regionStats(seeThroughBlue, x0, y0, x1, y1);
        // White text's contrast with the plate (WCAG: (1 + 0.05) / (L + 0.05), L the plate's relative luminance).
        const double luminance = srgbToLinear(glm::vec3(static_cast<float>(plateRed.meanLuma) / 255.0f)).r;
        const double contrast = 1.05 / (luminance + 0.05);
        std::printf("%s: plate over red r %.1f b %.1f, over blue r %.1f b %.1f; glass over red r %.1f b %.1f, over "
                    "blue r %.1f b %.1f; white text on the plate %.1f:1\n",
                    panel.name, plateRed.meanRed, plateRed.meanBlue, plateBlue.meanRed, plateBlue.meanBlue,
                    glassRed.meanRed, glassRed.meanBlue, glassBlue.meanRed, glassBlue.meanBlue, contrast);
        EXPECT_GT(glassRed.meanRed - glassBlue.meanRed, 20.0) << panel.name << ": the glass should show what is behind";
        EXPECT_EQ(plateRed.meanRed, plateBlue.meanRed) << panel.name << ": the plate shows what is behind it";
        EXPECT_EQ(plateRed.meanBlue, plateBlue.meanBlue) << panel.name << ": the plate shows what is behind it";
        EXPECT_GT(plateRed.lumaStdDev + (plateRed.maxLuma - plateRed.minLuma), 0.0) << panel.name << ": an unlit fill";
        EXPECT_GE(contrast, 4.5) << panel.name;
    }
}

TEST(ReduceTransparency, TheApiTurnsItOnAsTheMarkupDoes) {
    const Rgba8Image fromMarkup = render(panelsMarkup("#e0523f", true));
    const Rgba8Image fromCode = render(panelsMarkup("#e0523f", false), true);
    ASSERT_FALSE(fromMarkup.empty() || fromCode.empty());
    ASSERT_EQ(fromMarkup.width(), fromCode.width());
    int differing = 0;
    for (int y = 0; y < fromMarkup.height(); ++y) {
        for (int x = 0; x < fromMarkup.width(); ++x) differing += fromMarkup.at(x, y) == fromCode.at(x, y) ? 0 : 1;
    }
    EXPECT_EQ(differing, 0) << "Ui::setReduceTransparency(true) draws another picture than the markup";
}

// Four 80x80 liquid-glass panels side by side, one of each variant ("none" the glass as its material has it), all of
// tint #2f6fd8 (which the other variants' plates keep at 0.05 of it, as plain glass's does), each carrying a caption
// of `caption`'s colour made transparent (so that regular and tinted glass would veil themselves for it and nothing
// covers the plate), reduced to plates in a room of uniform radiance 1.
const char* const kVariants[] = {"none", "regular", "clear", "tinted"};
constexpr int kVariantX0 = 10, kVariantStep = 100, kVariantY0 = 10;
Rgba8Image variantPlates(bool reduce, bool variants = true, const std::string& caption = "#ffffff") {
    std::string panels;
    for (const char* variant : kVariants) {
        panels += std::string("<glass-panel variant=\"") + (variants ? variant : "none") +
                  "\" material=\"liquid-glass\" tint=\"#2f6fd8\" width=\"80\" height=\"80\" corner-radius=\"20\">"
                  "<label text=\"Caption\" font-size=\"12\" color=\"" + caption + "00\"/></glass-panel>";
    }
    const std::string markup =
        std::string("<ui width=\"400\" height=\"100\" bloom=\"0\" dither=\"false\" background=\"#ffffff\"") +
        (reduce ? " reduce-transparency=\"true\"" : "") +
        "><lighting tone-mapping=\"clamp\"/><row width=\"fill\" height=\"fill\" padding=\"10\" spacing=\"20\">" +
        panels + "</row></ui>";
    HeadlessScene scene = test::openHeadlessScene(markup, "variants.xml");
    if (!scene.ready()) return {};
    RadianceImage room(64, 32);
    for (int y = 0; y < room.height(); ++y) {
        for (int x = 0; x < room.width(); ++x) room.at(x, y) = glm::vec3(1.0f);
    }
    scene.lighting->submit(room.view(), Orientation{});
    return test::drawOnce(scene);
}

// The mean linear colour of `image` over the 40x40 middle of panel `index`.
glm::vec3 plateColour(const Rgba8Image& image, int index) {
    glm::dvec3 sum(0.0);
    const int x0 = kVariantX0 + index * kVariantStep + 20, y0 = kVariantY0 + 20;
    for (int y = y0; y < y0 + 40; ++y) {
        for (int x = x0; x < x0 + 40; ++x) {
            const Rgba8 p = image.at(x, y);
            sum += glm::dvec3(srgbToLinear(glm::vec3(p.r, p.g, p.b) / 255.0f));
        }
    }
    return glm::vec3(sum / 1600.0);
}

TEST(ReduceTransparency, TintedGlassBecomesAPlateOfItsTintAndTheOtherVariantsThePlainPlate) {
    const Rgba8Image plates = variantPlates(true), glass = variantPlates(false);
    ASSERT_FALSE(plates.empty() || glass.empty());
    writePng(plates, test::outputPath("render/reduce-transparency-variants.png"));
    const glm::vec3 tint = srgbToLinear(glm::vec3(0x2f, 0x6f, 0xd8) / 255.0f);
    const glm::vec3 tinted = plateColour(plates, 3);
    const glm::vec3 difference = glm::abs(tinted - tint);
    const float largest = std::max({difference.r, difference.g, difference.b});
    std::printf("tinted plate in a white room: linear %.4f %.4f %.4f, its tint %.4f %.4f %.4f: largest difference "
                "%.4f (bound 0.08)\n",
                tinted.r, tinted.g, tinted.b, tint.r, tint.g, tint.b, largest);
    // A lit dielectric of albedo `tint` in a room of radiance 1 sends back about (1 - F) * tint + F, F about 4%.
    EXPECT_LT(largest, 0.08f);
    // Regular and clear glass reduce to the very plate that glass of no variant in their place does.
    const Rgba8Image plain = variantPlates(true, false);
    ASSERT_FALSE(plain.empty());
    for (int index = 0; index <= 2; ++index) {
        const glm::vec3 plate = plateColour(plates, index);
        std::printf("%s plate %.4f %.4f %.4f\n", kVariants[index], plate.r, plate.g, plate.b);
        int differing = 0;
        const int x0 = kVariantX0 + index * kVariantStep - 10;
        for (int y = 0; y < plates.height(); ++y) {
            for (int x = x0; x < x0 + kVariantStep; ++x) differing += plates.at(x, y) == plain.at(x, y) ? 0 : 1;
        }
        EXPECT_EQ(differing, 0) << kVariants[index] << " reduces to another plate than plain glass";
    }
    // The plates hide the white behind them, which the glass shows (through its tint).
    EXPECT_LT(plateColour(plates, 0).b, 0.2f);
    EXPECT_GT(plateColour(glass, 0).b, 0.5f);
}

// WCAG 2's contrast between two linear colours.
double contrast(glm::vec3 a, glm::vec3 b) {
    const double la = relativeLuminance(a), lb = relativeLuminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

TEST(ReduceTransparency, GlassUnderDarkTextBecomesAPalePlateOnWhichTheTextKeeps4p5) {
    const glm::vec3 dark = srgbToLinear(glm::vec3(0x1c, 0x1c, 0x1e) / 255.0f), white(1.0f);
    const Rgba8Image underDark = variantPlates(true, false, "#1c1c1e"), underWhite = variantPlates(true, false);
    ASSERT_FALSE(underDark.empty() || underWhite.empty());
    writePng(underDark, test::outputPath("render/reduce-transparency-dark-text.png"));
    const glm::vec3 pale = plateColour(underDark, 0), deep = plateColour(underWhite, 0);
    std::printf("plate under dark text: linear %.4f %.4f %.4f, %.2f:1 with #1c1c1e (%.2f:1 on the dark plate); plate "
                "under white text %.4f %.4f %.4f, %.2f:1 with white\n",
                pale.r, pale.g, pale.b, contrast(pale, dark), contrast(deep, dark), deep.r, deep.g, deep.b,
                contrast(deep, white));
    EXPECT_GE(contrast(pale, dark), 4.5);
    EXPECT_GE(contrast(deep, white), 4.5);
    EXPECT_GT(pale.b, pale.r) << "the pale plate keeps the glass's blue tint";
}

}  // namespace
}  // namespace glint
