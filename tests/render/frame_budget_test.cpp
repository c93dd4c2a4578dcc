// <ui frame-budget>: frame times from a fake clock step glass down the ladder (no dispersion, a coarser blur,
// opaque plates) after three frames over the budget and back up after sixty under 80% of it; each step draws what
// the markup it stands for draws.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace glint {
namespace {

// What an application's frame loop measures, with a clock the test moves: each frame takes `seconds`.
struct FakeClock {
    double now = 0.0;
    void frame(Ui& ui, double seconds, int count = 1) {
        for (int i = 0; i < count; ++i) {
            const double start = now;
            now += seconds;
            ui.recordFrameTime(now - start);
        }
    }
};

// A lensing panel over a photograph; `extra` goes on <ui>, `dispersion` on its material.
std::string panelMarkup(const std::string& extra, const std::string& dispersion = "0.04") {
    return "<ui width=\"240\" height=\"160\" bloom=\"0\"" + extra +
           ">\n  <materials><material name=\"lens\" extends=\"liquid-glass\" frost=\"0.45\" dispersion=\"" + dispersion +
           "\"/></materials>\n  <stack width=\"fill\" height=\"fill\" align=\"center\">\n"
           "    <image src=\"sunset.png\" width=\"fill\" height=\"fill\"/>\n"
           "    <glass-panel material=\"lens\" width=\"160\" height=\"100\"/>\n  </stack>\n</ui>\n";
}

const std::string kName = test::sourcePath("samples/control-centre/budget.xml");  // beside the photograph

TEST(FrameBudget, StepsDownAfterThreeFramesOverAndUpAfterSixtyUnderEightyPercent) {
    UiLoadResult loaded = Ui::loadString(panelMarkup(" frame-budget=\"16ms\""), kName);
    ASSERT_TRUE(loaded.ui);
    Ui& ui = *loaded.ui;
    EXPECT_DOUBLE_EQ(ui.display().frameBudgetSeconds, 0.016);
    FakeClock clock;
    clock.frame(ui, 0.020, 2);
    EXPECT_EQ(ui.glassStep(), GlassStep::Full) << "two frames over are not yet three";
    clock.frame(ui, 0.010);  // within the budget: the count over starts again
    clock.frame(ui, 0.020, 2);
    EXPECT_EQ(ui.glassStep(), GlassStep::Full);
    clock.frame(ui, 0.020);
    EXPECT_EQ(ui.glassStep(), GlassStep::NoDispersion);
    clock.frame(ui, 0.020, 3);
    EXPECT_EQ(ui.glassStep(), GlassStep::LowerBlurResolution);
    clock.frame(ui, 0.020, 3);
    EXPECT_EQ(ui.glassStep(), GlassStep::OpaquePlates);
    clock.frame(ui, 0.020, 9);
    EXPECT_EQ(ui.glassStep(), GlassStep::OpaquePlates) << "the ladder ends at opaque plates";

    // Up: sixty frames in a row under 80% of the budget (12.8 ms); one at 15 ms, within the budget but over
    // 80% of it, holds the step and starts the count again.
    clock.frame(ui, 0.012, 59);
    clock.frame(ui, 0.015);
    clock.frame(ui, 0.012, 59);
    EXPECT_EQ(ui.glassStep(), GlassStep::OpaquePlates);
    clock.frame(ui, 0.012);
    EXPECT_EQ(ui.glassStep(), GlassStep::LowerBlurResolution);
    clock.frame(ui, 0.012, 120);
    EXPECT_EQ(ui.glassStep(), GlassStep::Full);
    clock.frame(ui, 0.001, 600);
    EXPECT_EQ(ui.glassStep(), GlassStep::Full);

    // The API's budget overrides the markup's; none draws glass in full again and ignores frame times.
    clock.frame(ui, 0.020, 3);
    ASSERT_EQ(ui.glassStep(), GlassStep::NoDispersion);
    ui.setFrameBudget(0.0);
    EXPECT_EQ(ui.glassStep(), GlassStep::Full);
    clock.frame(ui, 1.0, 10);
    EXPECT_EQ(ui.glassStep(), GlassStep::Full);
    ui.setFrameBudget(0.050);
    clock.frame(ui, 0.040, 10);
    EXPECT_EQ(ui.glassStep(), GlassStep::Full) << "40 ms frames fit a 50 ms budget";
}

TEST(FrameBudget, WithoutABudgetFrameTimesChangeNothing) {
    UiLoadResult loaded = Ui::loadString(panelMarkup(""), kName);
    ASSERT_TRUE(loaded.ui);
    EXPECT_EQ(loaded.ui->display().frameBudgetSeconds, 0.0);
    FakeClock clock;
    clock.frame(*loaded.ui, 1.0, 10);
    EXPECT_EQ(loaded.ui->glassStep(), GlassStep::Full);
}

struct Drawn {
    Rgba8Image pixels;
    int captures = -1;
};

// The panel's frame after `slowFrames` frames of 20 ms against a 16 ms budget, and then `fastFrames` of 5 ms.
Drawn drawAtStep(int slowFrames, int fastFrames = 0) {
    HeadlessScene scene = test::openHeadlessScene(panelMarkup(" frame-budget=\"16ms\""), kName);
    if (!scene.ready()) return {};
    FakeClock clock;
    clock.frame(*scene.ui, 0.020, slowFrames);
    clock.frame(*scene.ui, 0.005, fastFrames);
    return {test::drawOnce(scene), scene.renderer->lastBackdropCaptures()};
}

Drawn drawMarkup(const std::string& markup) {
    HeadlessScene scene = test::openHeadlessScene(markup, kName);
    if (!scene.ready()) return {};
    return {test::drawOnce(scene), scene.renderer->lastBackdropCaptures()};
}

struct Difference {
    int largest = 0;
    long pixels = 0;
    bool outsidePanel = false;  // any pixel differs outside the panel and its antialiased edge
};

Difference compare(const Rgba8Image& a, const Rgba8Image& b) {
    Difference d;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            const int most = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            if (most == 0) continue;
            d.largest = std::max(d.largest, most);
            ++d.pixels;
            d.outsidePanel |= x < 38 || x >= 202 || y < 28 || y >= 132;  // the panel is at (40, 30), 160x100
        }
    }
    return d;
}

TEST(FrameBudget, EachStepDrawsWhatItsLadderSays) {
    const Drawn full = drawAtStep(0), noDispersion = drawAtStep(3), coarser = drawAtStep(6), opaque = drawAtStep(9);
    ASSERT_FALSE(full.pixels.empty() || noDispersion.pixels.empty() || coarser.pixels.empty() || opaque.pixels.empty());

    // Step 1 is the panel without dispersion, to the bit; it differs from the full look at the rim only.
    const Drawn withoutDispersion = drawMarkup(panelMarkup("", "0"));
    EXPECT_EQ(compare(noDispersion.pixels, withoutDispersion.pixels).pixels, 0);
    const Difference dispersion = compare(full.pixels, noDispersion.pixels);
    EXPECT_GT(dispersion.pixels, 0);
    EXPECT_FALSE(dispersion.outsidePanel);

    // Step 2 blurs at a quarter of the resolution: the panel changes a little, nothing outside it does.
    const Difference blur = compare(noDispersion.pixels, coarser.pixels);
    std::printf("step 1 -> 2 (the blur at 1/8 instead of 1/4 resolution): %ld pixels differ, by at most %d/255\n",
                blur.pixels, blur.largest);
    EXPECT_GT(blur.pixels, 0);
    EXPECT_FALSE(blur.outsidePanel);
    EXPECT_EQ(coarser.captures, 1);

    // Step 3 is reduce-transparency's opaque plate, to the bit, and takes no capture.
    const Drawn reduced = drawMarkup(panelMarkup(" reduce-transparency=\"true\""));
    EXPECT_EQ(compare(opaque.pixels, reduced.pixels).pixels, 0);
    EXPECT_EQ(opaque.captures, 0);

    // Sixty fast frames take opaque plates back up to the coarser blur, which draws as it did on the way down.
    const Drawn back = drawAtStep(9, 60);
    EXPECT_EQ(compare(back.pixels, coarser.pixels).pixels, 0);
}

}  // namespace
}  // namespace glint
