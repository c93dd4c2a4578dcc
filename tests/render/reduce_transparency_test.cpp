// Reduced transparency: every glass, frosted or lensing, becomes an opaque lit plate, from markup
// (<ui reduce-transparency>) or from C++ (Ui::setReduceTransparency), and white text on it keeps 4.5:1.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "pixel_stats.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdio>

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

}  // namespace
}  // namespace glint
