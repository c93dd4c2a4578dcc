// One capture of what is behind glass serves every glass that nothing drawn since has touched within its reads:
// ten panels apart from each other take one capture, and each shows what it shows when it is the only glass of
// the frame (the capture of that panel alone, as each glass took before). Glass over glass takes another capture,
// after the glass beneath is drawn.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "render/src/command_bounds.h"
#include "render/src/glass_captures.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace glint {
namespace {

constexpr int kPanels = 10, kColumns = 5;
constexpr int kSide = 50, kSpacing = 70, kLeft = 55, kTop = 95;  // the grid is centred in 640x360

// Ten panels over a photograph, frosted and lensing in turns, each with a label; panel `onlyGlass` alone glass
// and the others plastic when it is 0..9, every panel glass when it is -1. The panels are 70 pixels apart, more
// than the reads of either glass reach (glassReadMargin: 44 and 56 pixels).
std::string panelsMarkup(int onlyGlass) {
    std::string markup = "<ui width=\"640\" height=\"360\" bloom=\"0\" dither=\"false\">\n"
                         "  <stack width=\"fill\" height=\"fill\" align=\"center\">\n"
                         "    <image src=\"sunset.png\" width=\"fill\" height=\"fill\"/>\n"
                         "    <grid columns=\"5\" spacing=\"70\">\n";
    for (int k = 0; k < kPanels; ++k) {
        const bool glass = onlyGlass < 0 || onlyGlass == k;
        const char* material = !glass ? "plastic" : k % 2 == 0 ? "frosted-glass" : "liquid-glass";
        markup += "      <glass-panel material=\"" + std::string(material) +
                  "\" width=\"50\" height=\"50\"><label text=\"" + std::to_string(k) + "\"/></glass-panel>\n";
    }
    return markup + "    </grid>\n  </stack>\n</ui>\n";
}

struct Frame {
    Rgba8Image pixels;
    int captures = -1;
};

Frame draw(const std::string& markup) {
    // Named beside the control centre's photograph, which the markup loads.
    HeadlessScene scene = test::openHeadlessScene(markup, test::sourcePath("samples/control-centre/panels.xml"));
    Frame frame{test::drawOnce(scene)};
    if (scene.ready()) frame.captures = scene.renderer->lastBackdropCaptures();
    return frame;
}

TEST(GlassCapture, TenPanelsApartShareOneCaptureAndEachShowsWhatItShowsAlone) {
    const Frame all = draw(panelsMarkup(-1));
    ASSERT_GT(all.pixels.width(), 0);
    EXPECT_EQ(all.captures, 1);
    int largest = 0;
    long differing = 0, compared = 0;
    for (int k = 0; k < kPanels; ++k) {
        const Frame alone = draw(panelsMarkup(k));
        ASSERT_EQ(alone.pixels.width(), all.pixels.width());
        EXPECT_EQ(alone.captures, 1);
        // Panel k, and the next one, which is plastic in `alone`: there the frames must differ, or the panels
        // compared would not be where the test looks.
        int plasticDiffers = 0;
        for (const int panel : {k, (k + 1) % kPanels}) {
            // The panel and its antialiased edge.
            const int x0 = kLeft + (panel % kColumns) * (kSide + kSpacing) - 2;
            const int y0 = kTop + (panel / kColumns) * (kSide + kSpacing) - 2;
            for (int y = y0; y < y0 + kSide + 4; ++y) {
                for (int x = x0; x < x0 + kSide + 4; ++x) {
                    const Rgba8 a = all.pixels.at(x, y), b = alone.pixels.at(x, y);
                    const int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
                    if (panel != k) {
                        plasticDiffers += d > 8;
                        continue;
                    }
                    largest = std::max(largest, d);
                    differing += d > 0;
                    ++compared;
                }
            }
        }
        EXPECT_GT(plasticDiffers, kSide * kSide / 2) << "panel " << (k + 1) % kPanels << " looks the same in plastic";
    }
    std::printf("10 panels in one capture against each panel alone: %ld pixels compared, %ld differ, largest "
                "difference %d/255 (bound 0)\n", compared, differing, largest);
    EXPECT_EQ(largest, 0);
}

TEST(GlassCapture, GlassOverGlassTakesASecondCaptureAfterTheGlassBeneath) {
    const std::string markup = "<ui width=\"320\" height=\"200\" bloom=\"0\">\n"
                               "  <stack width=\"fill\" height=\"fill\" align=\"center\">\n"
                               "    <image src=\"sunset.png\" width=\"fill\" height=\"fill\"/>\n"
                               "    <glass-panel width=\"240\" height=\"140\"/>\n"
                               "    <glass-panel material=\"liquid-glass\" width=\"80\" height=\"60\"/>\n"
                               "  </stack>\n</ui>\n";
    EXPECT_EQ(draw(markup).captures, 2);
    EXPECT_EQ(draw("<ui width=\"64\" height=\"64\"><button/></ui>").captures, 0);
}

// The plan alone: glass joins the latest capture until something drawn since then writes into what it reads.
TEST(GlassCapture, PlanStartsACaptureWhereAGlassReadsWhatWasDrawnSinceTheLast) {
    Material glass;
    glass.transmission = 1.0f;
    glass.frost = 0.45f;  // reads 44.4 pixels beyond its rectangle
    Material plastic;
    const auto surface = [](Rect rect, const Material& m) {
        LitSurface s;
        s.rect = rect;
        s.material = m;
        return DrawCommand(s);
    };
    const std::vector<DrawCommand> commands = {
        surface({0, 0, 400, 400}, plastic),     // the backdrop
        surface({10, 10, 40, 40}, glass),       // capture 1
        surface({200, 10, 40, 40}, glass),      // 150 pixels from the first: joins it
        surface({200, 200, 40, 40}, plastic),   // drawn after capture 1...
        surface({210, 260, 40, 40}, glass),     // ...within this glass's reads: capture 2
        surface({10, 200, 40, 40}, glass),      // nothing since capture 2 within its reads: joins it
        surface({20, 20, 20, 20}, glass),       // over the first glass, which capture 2 holds: joins it
        surface({20, 210, 20, 20}, glass),      // over the glass drawn since capture 2: capture 3
    };
    std::vector<Rect> reaches;
    for (const DrawCommand& c : commands) reaches.push_back(boundsOf(c, 1.0f));
    const GlassCaptures plan =
        planGlassCaptures(commands, reaches, std::vector<bool>(commands.size(), true), 1.0f, {400, 400});
    ASSERT_EQ(plan.captures.size(), 3u);
    EXPECT_EQ(plan.captures[0].before, 1u);
    EXPECT_EQ(plan.captures[1].before, 4u);
    EXPECT_EQ(plan.captures[2].before, 7u);
    // One sigma per capture; the first capture's two regions are apart, so they stay two.
    ASSERT_EQ(plan.captures[0].blurs.size(), 1u);
    EXPECT_EQ(plan.captures[0].blurs[0].regions.size(), 2u);
    EXPECT_EQ(plan.blurOf, (std::vector<int>{-1, 0, 0, -1, 0, 0, 0, 0}));
}

}  // namespace
}  // namespace glint
