// <scroll-view> on a loaded UI: a flick against the closed form of its exponential deceleration, the rubber band
// and the spring back against theirs, the wheel, two-way scroll-y and on-scroll, the keys, focus moving into view,
// and hit testing clipped to the viewport.
#include <glint/Ui.h>

#include "markup/ui_internals.h"
#include "widgets/frame_description.h"
#include "markup_loading.h"
#include "widgets/scroll_motion.h"
#include "widgets/scrolling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {
namespace {

// A 200-pixel viewport (inside 10 pixels of padding) over 20 buttons of 40 pixels 10 apart: 990 pixels of
// content, a range of 790.
constexpr const char* kMarkup = R"(<ui width="300" height="260">
  <data><value name="view.y" type="number" default="0"/></data>
  <column padding="20" spacing="10">
    <button id="above" text="Above" height="20"/>
    <scroll-view id="list" width="240" height="220" padding="10" spacing="10" scroll-y="{view.y}" on-scroll="scrolled">
      <button id="b0" height="40" width="fill"/><button id="b1" height="40" width="fill"/>
      <button id="b2" height="40" width="fill"/><button id="b3" height="40" width="fill"/>
      <button id="b4" height="40" width="fill"/><button id="b5" height="40" width="fill"/>
      <button id="b6" height="40" width="fill"/><button id="b7" height="40" width="fill"/>
      <button id="b8" height="40" width="fill"/><button id="b9" height="40" width="fill"/>
      <button id="b10" height="40" width="fill"/><button id="b11" height="40" width="fill"/>
      <button id="b12" height="40" width="fill"/><button id="b13" height="40" width="fill"/>
      <button id="b14" height="40" width="fill"/><button id="b15" height="40" width="fill"/>
      <button id="b16" height="40" width="fill"/><button id="b17" height="40" width="fill"/>
      <button id="b18" height="40" width="fill"/><button id="b19" height="40" width="fill"/>
    </scroll-view>
  </column>
</ui>)";
constexpr float kViewport = 200.0f, kRange = 790.0f;

class ScrollView : public ::testing::Test {
protected:
    void SetUp() override {
        ui = test::loadClean(kMarkup, "scroll.xml");
        ASSERT_TRUE(ui);
        ui->layout({300, 260});
        ui->registerHandler("scrolled", [this](const UiEvent& event) {
            EXPECT_EQ(event.name, "scroll");
            ++scrolls;
        });
        const UiRect frame = ui->frameOf("list").value();
        centreX = frame.x + 0.5f * frame.width;
        centreY = frame.y + 0.5f * frame.height;
    }
    Widget& widget(const std::string& id) {
        Widget* found = nullptr;
        auto visit = [&](auto&& self, Widget& w) -> void {
            if (w.id == id) found = &w;
            for (auto& child : w.children) self(self, *child);
        };
        visit(visit, UiInternals::tree(*ui).root);
        return *found;
    }
    ScrollAxis& axis() { return widget("list").scroll.y; }
    void pointer(PointerEvent::Type type, float dy) { ui->handlePointer({type, centreX, centreY + dy}); }
    // Presses at the centre and moves the pointer by `step` pixels `steps` times, `seconds` apart.
    void dragBy(float step, int steps, double seconds) {
        pointer(PointerEvent::Type::Move, 0.0f);
        pointer(PointerEvent::Type::Press, 0.0f);
        for (int i = 1; i <= steps; ++i) {
            ui->update(seconds);
            pointer(PointerEvent::Type::Move, step * static_cast<float>(i));
        }
    }
    double modelY() { return std::get<double>(ui->data("view.y").value()); }

    std::unique_ptr<Ui> ui;
    float centreX = 0.0f, centreY = 0.0f;
    int scrolls = 0;
};

TEST_F(ScrollView, ContentLaysOutShiftedByTheScrollPositionAndLearnsItsRange) {
    EXPECT_FLOAT_EQ(axis().viewport, kViewport);
    EXPECT_FLOAT_EQ(axis().range, kRange);
    const float top = ui->frameOf("b0").value().y;
    ASSERT_TRUE(ui->setProperty("list", "scroll-y", "125"));
    ui->layout({300, 260});
    EXPECT_FLOAT_EQ(ui->frameOf("b0").value().y, top - 125.0f);
    ASSERT_TRUE(ui->setProperty("list", "scroll-y", "5000"));
    ui->layout({300, 260});
    EXPECT_EQ(ui->property("list", "scroll-y").value(), "790") << "held within the range";
}

TEST_F(ScrollView, AFlickDeceleratesAsItsClosedFormSays) {
    // 12 moves of 10 pixels up, 1/120 s apart: 1200 pixels per second over the last 0.1 s.
    dragBy(-10.0f, 12, 1.0 / 120.0);
    const float released = axis().position;
    EXPECT_FLOAT_EQ(released, 120.0f) << "the content follows the pointer";
    pointer(PointerEvent::Type::Release, -120.0f);
    ASSERT_EQ(axis().motion, AxisMotion::Flung);
    const double v0 = 1200.0, tau = kFlingTimeConstant;
    EXPECT_NEAR(axis().velocity, v0, 1e-3);
    // Uneven steps, as frames come: each lands where x(t) = x0 + v0 tau (1 - exp(-t / tau)) says.
    const double steps[] = {0.004, 0.016, 0.017, 0.033, 0.05, 0.1, 0.0011, 0.2, 0.25, 0.4};
    double t = 0.0, worst = 0.0;
    for (const double step : steps) {
        ui->update(step);
        t += step;
        const double expected = released + v0 * tau * (1.0 - std::exp(-t / tau));
        worst = std::max(worst, std::abs(axis().position - expected));
        EXPECT_NEAR(axis().velocity, v0 * std::exp(-t / tau), 0.01) << "at " << t << " s";
    }
    std::printf("flick: largest distance from the closed form over %.2f s: %.2g px\n", t, worst);
    EXPECT_LT(worst, 2e-4);
    ui->update(10.0);
    EXPECT_EQ(axis().motion, AxisMotion::Still);
    EXPECT_NEAR(axis().position, released + v0 * tau, kFlingStopSpeed * tau + 1e-3) << "v0 tau in all";
    EXPECT_NEAR(modelY(), axis().position, 1e-3) << "scroll-y flows into the model";
}

TEST_F(ScrollView, ADragPastTheStartStretchesABoundedRubberBandThatSpringsBack) {
    dragBy(30.0f, 10, 1.0 / 60.0);  // 300 pixels down from the top
    const float limit = kOverscrollLimitFraction * kViewport;
    const float stretched = -limit * 300.0f / (300.0f + limit);
    EXPECT_FLOAT_EQ(axis().position, stretched);
    ui->update(0.2);  // held still: nothing in the last 0.1 s moves
    pointer(PointerEvent::Type::Release, 300.0f);
    ASSERT_EQ(axis().motion, AxisMotion::Springing);
    EXPECT_EQ(axis().velocity, 0.0f);
    // From rest at o0: o(t) = o0 (1 + w t) exp(-w t).
    const double w = kSpringRate, o0 = stretched;
    double t = 0.0, worst = 0.0;
    for (const double step : {0.01, 0.02, 0.0166, 0.05, 0.03, 0.1}) {
        ui->update(step);
        t += step;
        worst = std::max(worst, std::abs(axis().position - o0 * (1.0 + w * t) * std::exp(-w * t)));
    }
    std::printf("spring: largest distance from the closed form over %.2f s: %.2g px\n", t, worst);
    EXPECT_LT(worst, 1e-5);
    ui->update(2.0);
    EXPECT_EQ(axis().motion, AxisMotion::Still);
    EXPECT_EQ(axis().position, 0.0f);

    // However far the pointer goes, the band stays within its limit.
    dragBy(400.0f, 10, 1.0 / 60.0);
    EXPECT_GT(axis().position, -limit);
    EXPECT_LT(axis().position, -0.99f * limit);
    pointer(PointerEvent::Type::Release, 4000.0f);
}

TEST_F(ScrollView, AFlickIntoTheEndOverscrollsWithinTheLimitAndSettlesThere) {
    ASSERT_TRUE(ui->setProperty("list", "scroll-y", "700"));
    dragBy(-40.0f, 6, 1.0 / 120.0);  // 4800 pixels per second toward the end
    pointer(PointerEvent::Type::Release, -240.0f);
    float deepest = 0.0f;
    for (int frame = 0; frame < 120; ++frame) {
        ui->update(1.0 / 60.0);
        deepest = std::max(deepest, axis().overscroll());
    }
    std::printf("flick into the end: deepest overscroll %.1f px (limit %.1f)\n", deepest,
                kOverscrollLimitFraction * kViewport);
    EXPECT_GT(deepest, 0.0f);
    EXPECT_LE(deepest, kOverscrollLimitFraction * kViewport);
    EXPECT_EQ(axis().motion, AxisMotion::Still);
    EXPECT_EQ(axis().position, kRange);
}

TEST_F(ScrollView, APressOnMovingContentStopsItAndClicksNothing) {
    int clicks = 0;
    ui->registerHandler("b3", [&](const UiEvent&) { ++clicks; });
    dragBy(-10.0f, 12, 1.0 / 120.0);
    pointer(PointerEvent::Type::Release, -120.0f);
    ui->update(0.05);
    pointer(PointerEvent::Type::Press, 0.0f);
    EXPECT_EQ(axis().velocity, 0.0f);
    const float caught = axis().position;
    pointer(PointerEvent::Type::Release, 0.0f);
    ui->update(1.0);
    EXPECT_EQ(axis().position, caught);
    EXPECT_EQ(clicks, 0);
}

TEST_F(ScrollView, TheWheelMovesTheContentWithinItsEndsIntoTheModelAndOnScroll) {
    EXPECT_TRUE(ui->handleWheel({centreX, centreY, 0.0f, -240.0f}));
    EXPECT_EQ(ui->property("list", "scroll-y").value(), "240");
    EXPECT_EQ(modelY(), 240.0);
    EXPECT_EQ(scrolls, 1);
    EXPECT_TRUE(ui->scroll("list", 0.0f, -10000.0f));
    EXPECT_EQ(modelY(), kRange);
    EXPECT_FALSE(ui->scroll("list", 0.0f, -10.0f).value()) << "at the end nothing moves";
    EXPECT_EQ(scrolls, 2);
    EXPECT_FALSE(ui->handleWheel({5.0f, 5.0f, 0.0f, 100.0f})) << "no scroll view there";
    ASSERT_TRUE(ui->setData("view.y", 30.0));
    EXPECT_EQ(ui->property("list", "scroll-y").value(), "30") << "the model moves the view";
    EXPECT_EQ(ui->scroll("above", 0.0f, 1.0f).error(), "'above' is a <button>, not a scroll view");
    EXPECT_EQ(ui->scroll("lst", 0.0f, 1.0f).error(), "no widget with id 'lst'; did you mean 'list'?");
}

TEST_F(ScrollView, TheKeysScrollTheViewThatHoldsTheFocus) {
    EXPECT_FALSE(ui->handleKey(NavigationKey::Down)) << "nothing focused";
    ui->handleKey(NavigationKey::Tab);  // "above"
    ui->handleKey(NavigationKey::Tab);  // the scroll view itself
    ASSERT_EQ(ui->focusedId(), "list");
    EXPECT_TRUE(ui->handleKey(NavigationKey::Down));
    EXPECT_EQ(modelY(), kScrollLinePixels);
    EXPECT_TRUE(ui->handleKey(NavigationKey::PageDown));
    EXPECT_EQ(modelY(), kScrollLinePixels + kViewport - kScrollLinePixels);
    EXPECT_TRUE(ui->handleKey(NavigationKey::End));
    EXPECT_EQ(modelY(), kRange);
    EXPECT_TRUE(ui->handleKey(NavigationKey::Up));
    EXPECT_EQ(modelY(), kRange - kScrollLinePixels);
    EXPECT_TRUE(ui->handleKey(NavigationKey::Home));
    EXPECT_EQ(modelY(), 0.0);
    EXPECT_FALSE(ui->handleKey(NavigationKey::Left)) << "it does not scroll sideways";
}

TEST_F(ScrollView, FocusMovesIntoViewAndHitTestsStopAtTheViewport) {
    const UiRect view = ui->frameOf("list").value();
    const float bottom = view.y + view.height - 10.0f;  // the viewport's, inside the padding
    EXPECT_EQ(ui->hitTest(centreX, ui->frameOf("b6").value().y + 20.0f), "") << "b6 lies below the viewport";
    for (int i = 0; i < 2 + 7 && ui->focusedId() != "b6"; ++i) ui->handleKey(NavigationKey::Tab);
    ASSERT_EQ(ui->focusedId(), "b6");
    const UiRect b6 = ui->frameOf("b6").value();
    EXPECT_FLOAT_EQ(b6.y + b6.height, bottom) << "scrolled just far enough";
    EXPECT_EQ(modelY(), 6 * 50 + 40 - kViewport);
    EXPECT_EQ(ui->hitTest(centreX, b6.y + 20.0f), "b6");
    ui->handleKey(NavigationKey::ShiftTab);  // b5, in view already: nothing moves
    EXPECT_EQ(modelY(), 6 * 50 + 40 - kViewport);
    for (int i = 0; i < 3; ++i) ui->handleKey(NavigationKey::ShiftTab);  // b4 and b3 are in view, b2 is not
    EXPECT_EQ(ui->focusedId(), "b2");
    EXPECT_EQ(modelY(), 2 * 50) << "b2 came into view at the top";
}

TEST_F(ScrollView, ContentFarOutOfViewIsNotDescribedAndTheRestIsClippedToTheViewport) {
    FrameDescription frame;
    UiInternals::prepareFrame(*ui, {300, 260}, 1.0f, frame);
    // The viewport is y 50..270 on the frame; rows more than 256 pixels below it (b10 on, from y 560) are left out.
    std::size_t clipped = 0;
    for (const DrawCommand& command : frame.commands) {
        if (!clipOf(command)) continue;
        ++clipped;
        EXPECT_EQ(*clipOf(command), (Rect{20.0f, 50.0f, 240.0f, 220.0f}));
    }
    EXPECT_EQ(clipped, 10u) << "b0..b9, one surface each";
    ASSERT_TRUE(ui->setProperty("list", "scroll-y", "790"));
    UiInternals::prepareFrame(*ui, {300, 260}, 1.0f, frame);
    clipped = 0;
    for (const DrawCommand& command : frame.commands) clipped += clipOf(command).has_value();
    EXPECT_EQ(clipped, 10u) << "b10..b19 at the end";
}

TEST(ScrollViewDrags, APressOnASliderDragsTheSliderNotTheContent) {
    std::unique_ptr<Ui> ui = test::loadClean(R"(<ui width="200" height="120">
  <scroll-view id="view" width="200" height="120">
    <slider id="volume" width="180" height="30"/>
    <spacer height="400"/>
  </scroll-view>
</ui>)", "drags.xml");
    ASSERT_TRUE(ui);
    ui->layout({200, 120});
    ui->handlePointer({PointerEvent::Type::Press, 90.0f, 15.0f});
    for (int i = 1; i <= 10; ++i) ui->handlePointer({PointerEvent::Type::Move, 120.0f, 15.0f - 10.0f * static_cast<float>(i)});
    ui->handlePointer({PointerEvent::Type::Release, 120.0f, -85.0f});
    ui->update(1.0);
    EXPECT_EQ(ui->property("view", "scroll-y").value(), "0");
    EXPECT_NE(ui->property("volume", "value").value(), "0") << "the slider followed the pointer";
}

TEST_F(ScrollView, TheBarShowsWhileScrollingAndFadesAfter) {
    ScrollState& scroll = widget("list").scroll;
    EXPECT_EQ(scroll.barOpacity(), 0.0f);
    ui->scroll("list", 0.0f, -50.0f);
    EXPECT_EQ(scroll.barOpacity(), 1.0f);
    ui->update(kScrollBarHoldSeconds);
    EXPECT_EQ(scroll.barOpacity(), 1.0f);
    ui->update(0.5 * kScrollBarFadeSeconds);
    EXPECT_NEAR(scroll.barOpacity(), 0.5f, 1e-4);
    ui->update(kScrollBarFadeSeconds);
    EXPECT_EQ(scroll.barOpacity(), 0.0f);
    EXPECT_FALSE(isScrolling(UiInternals::tree(*ui).root));
}

}  // namespace
}  // namespace glint
