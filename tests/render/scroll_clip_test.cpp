// A scroll view clips what it holds: content scrolled out of view adds nothing to the frame (its glow included),
// glass half out of view is drawn (blurred backdrop and all) only inside the viewport, and renderIfChanged after
// each scroll and each step of a flick gives the whole frame's pixels to the bit.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace glint {
namespace {

// The viewport: x 40..160, y 40..120 (the column's padding places it). In the glowing content the button sits
// 85 pixels down, out of view but inside the frame; in the glass content the panel straddles the viewport's bottom edge.
std::string markup(const std::string& bloom, const std::string& content) {
    return std::string(R"(<ui width="200" height="160" background="#304050" bloom=")") + bloom + R"(">
  <column padding="40" spacing="0">
    <scroll-view id="view" width="120" height="80" spacing="10">
)" + content + R"(
    </scroll-view>
  </column>
</ui>)";
}

constexpr const char* kGlowingContent = R"(
      <spacer height="85"/>
      <button id="glow" text="Glow" width="fill" emission="#ffa040" emission-strength="12"/>
      <spacer height="200"/>)";

constexpr const char* kGlassContent = R"(
      <spacer height="50"/>
      <label text="Under the glass" font-size="18"/>
      <glass-panel id="glass" width="fill" height="60" material="frosted-glass"/>
      <spacer height="300"/>)";

constexpr int kLeft = 40, kTop = 40, kRight = 160, kBottom = 120;

bool inViewport(int x, int y) { return x >= kLeft && x < kRight && y >= kTop && y < kBottom; }

// Pixels of `a` and `b` that differ, outside the viewport (or inside it).
int differing(const Rgba8Image& a, const Rgba8Image& b, bool inside) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            if (inViewport(x, y) != inside) continue;
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            count += p.r != q.r || p.g != q.g || p.b != q.b;
        }
    }
    return count;
}

TEST(ScrollClip, ContentScrolledOutOfViewAddsNothingNotEvenItsGlow) {
    HeadlessScene scene = test::openHeadlessScene(markup("0.3", kGlowingContent), "glow.xml");
    ASSERT_TRUE(scene.ready());
    const Rgba8Image glowing = test::drawOnce(scene);
    ASSERT_TRUE(scene.ui->setProperty("glow", "emission-strength", "0"));
    const Rgba8Image dark = test::drawOnce(scene);
    EXPECT_EQ(differing(glowing, dark, false) + differing(glowing, dark, true), 0)
        << "a glowing button just below the viewport (frame y 125..173) reaches the frame";

    // In view, the same button glows, and its bloom spreads past the viewport's edge as a lens's would.
    ASSERT_TRUE(scene.ui->setProperty("view", "scroll-y", "80"));
    const Rgba8Image shownDark = test::drawOnce(scene);
    ASSERT_TRUE(scene.ui->setProperty("glow", "emission-strength", "12"));
    const Rgba8Image shownGlowing = test::drawOnce(scene);
    const int inside = differing(shownGlowing, shownDark, true), outside = differing(shownGlowing, shownDark, false);
    std::printf("the button in view changes %d pixels inside the viewport and %d outside (its glow)\n", inside, outside);
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 0);
}

TEST(ScrollClip, GlassHalfOutOfViewDrawsOnlyInsideTheViewport) {
    HeadlessScene scene = test::openHeadlessScene(markup("0", kGlassContent), "glass.xml");
    ASSERT_TRUE(scene.ready());
    // The panel spans content y 72..132 (50 + the label's 22), the viewport's bottom is at content y 80 + scroll.
    ASSERT_TRUE(scene.ui->setProperty("view", "scroll-y", "20"));
    const Rgba8Image withGlass = test::drawOnce(scene);
    ASSERT_TRUE(scene.ui->setProperty("glass", "opacity", "0"));
    const Rgba8Image without = test::drawOnce(scene);
    const int inside = differing(withGlass, without, true), outside = differing(withGlass, without, false);
    std::printf("the glass changes %d pixels inside the viewport and %d outside\n", inside, outside);
    EXPECT_GT(inside, 500) << "the glass shows inside";
    EXPECT_EQ(outside, 0) << "nothing of the glass, its blur or its edge, passes the viewport";
}

// Two scenes of the same UI take the same input; one draws with renderIfChanged, the other whole frames.
TEST(ScrollClip, RenderIfChangedWhileScrollingAndFlickingGivesTheWholeFramesPixels) {
    const std::string ui = markup("0.2", std::string(kGlassContent) + kGlowingContent);
    HeadlessScene parts = test::openHeadlessScene(ui, "parts.xml");
    HeadlessScene whole = test::openHeadlessScene(ui, "whole.xml");
    ASSERT_TRUE(parts.ready() && whole.ready());
    ASSERT_TRUE(parts.renderer->renderIfChanged(*parts.ui, *parts.lighting));
    const auto both = [&](auto&& act) {
        act(*parts.ui);
        act(*whole.ui);
    };
    int frame = 0, partial = 0;
    const auto compare = [&](const char* what) {
        ++frame;
        const Result<bool> drawn = parts.renderer->renderIfChanged(*parts.ui, *parts.lighting);
        ASSERT_TRUE(drawn) << drawn.error();
        if (drawn.value() && parts.renderer->lastRedrawnShare() < 1.0f) ++partial;
        const Rgba8Image a = parts.renderer->readPixels(), b = test::drawOnce(whole);
        ASSERT_EQ(std::memcmp(a.data(), b.data(), sizeof(Rgba8) * 200 * 160), 0) << what << ", frame " << frame;
    };
    for (int step = 0; step < 6; ++step) {
        both([](Ui& u) { u.scroll("view", 0.0f, -17.0f); });
        compare("a wheel step");
    }
    both([](Ui& u) { u.update(1.0); });  // the bar fades
    compare("the bar faded");
    const float x = 100.0f, y = 80.0f;
    both([&](Ui& u) {
        u.handlePointer({PointerEvent::Type::Press, x, y});
        for (int i = 1; i <= 6; ++i) {
            u.update(1.0 / 60.0);
            u.handlePointer({PointerEvent::Type::Move, x, y - 12.0f * static_cast<float>(i)});
        }
        u.handlePointer({PointerEvent::Type::Release, x, y - 72.0f});
    });
    compare("the drag");
    for (int step = 0; step < 40; ++step) {
        both([](Ui& u) { u.update(1.0 / 30.0); });
        compare("a step of the flick");
    }
    std::printf("%d of %d frames were drawn in parts\n", partial, frame);
    EXPECT_GT(partial, frame / 2);
}

}  // namespace
}  // namespace glint
