// Page transitions at stated times against a reference written here: where the two pages' buttons are drawn and
// how opaque (slide by page order, fade, zoom), the easing found by bisection on the cubic Bezier; that only the
// shown page and the one leaving are laid out and drawn; the focus moving into the new page; a bound current
// naming no page reported once.
#include <glint/Ui.h>

#include "markup/ui_internals.h"
#include "markup_loading.h"
#include "reference_ease.h"
#include "widgets/frame_description.h"
#include "widgets/pages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace glint {
namespace {

using test::referenceEase;

// Three pages, each a button at the same place (the pages' padding), each with a caption of its own.
std::string markup(const std::string& transition) {
    return R"(<ui width="400" height="300">
  <data><value name="nav.page" type="text" default="home"/></data>
  <pages id="pages" current="{nav.page}" padding="20" width="fill" height="fill" )" + transition + R"(>
    <page name="home"><column><button id="open" text="Open" width="120" height="40"/></column></page>
    <page name="settings"><column><button id="sound" text="Sound" width="120" height="40"/></column></page>
    <page name="about"><column><button id="credits" text="Credits" width="120" height="40"/></column></page>
  </pages>
</ui>)";
}

std::unique_ptr<Ui> loaded(const std::string& transition) {
    auto ui = test::loadClean(markup(transition), "pages.xml");
    if (ui) ui->layout({400, 300});
    return ui;
}

// The lit surface of the button whose caption is `caption`, found through its caption's text run (drawn after it).
struct Drawn {
    bool found = false;
    Rect rect;
    float opacity = 0.0f;
    float fontSize = 0.0f;
};
Drawn buttonDrawn(Ui& ui, const std::string& caption) {
    FrameDescription frame;
    ui.layout({400, 300});
    UiInternals::prepareFrame(ui, {400, 300}, 1.0f, frame);
    for (std::size_t i = 1; i < frame.commands.size(); ++i) {
        const TextRun* text = std::get_if<TextRun>(&frame.commands[i]);
        const LitSurface* surface = std::get_if<LitSurface>(&frame.commands[i - 1]);
        if (text && surface && text->text == caption) return {true, surface->rect, surface->opacity, text->fontSize};
    }
    return {};
}

std::size_t surfaces(Ui& ui) {
    FrameDescription frame;
    ui.layout({400, 300});
    UiInternals::prepareFrame(ui, {400, 300}, 1.0f, frame);
    std::size_t count = 0;
    for (const DrawCommand& command : frame.commands) count += std::holds_alternative<LitSurface>(command) ? 1 : 0;
    return count;
}

TEST(PageTransitions, SlideMovesBothPagesByPageOrderAtStatedTimes) {
    auto ui = loaded(R"(transition="slide" duration="400ms" easing="ease-in-out")");
    ASSERT_TRUE(ui);
    const float width = ui->frameOf("pages").value().width;  // 400
    ASSERT_TRUE(ui->setData("nav.page", std::string("settings")));
    double worst = 0.0, clock = 0.0;
    for (const double t : {0.0, 0.1, 0.2, 0.3, 0.39}) {
        ui->update(t - clock);
        clock = t;
        const double p = referenceEase(0.42, 0, 0.58, 1, t / 0.4);
        const Drawn leaving = buttonDrawn(*ui, "Open"), arriving = buttonDrawn(*ui, "Sound");
        ASSERT_TRUE(leaving.found && arriving.found) << "both pages are drawn at " << t << " s";
        const double leavingX = 20 - p * width, arrivingX = 20 + (1 - p) * width;  // forward: both move left
        std::printf("  %.2f s: home's button at x %.3f (reference %.3f), settings' at %.3f (%.3f)\n", t, leaving.rect.x,
                    leavingX, arriving.rect.x, arrivingX);
        worst = std::max({worst, std::abs(leaving.rect.x - leavingX), std::abs(arriving.rect.x - arrivingX)});
        EXPECT_FLOAT_EQ(leaving.rect.y, 20.0f);
        EXPECT_FLOAT_EQ(arriving.opacity, 1.0f);
    }
    std::printf("slide forward: worst position error %.3g px\n", worst);
    EXPECT_LT(worst, 5e-5);
    ui->update(0.02);
    EXPECT_FALSE(buttonDrawn(*ui, "Open").found) << "the transition over, the home page is no longer drawn";
    EXPECT_FLOAT_EQ(buttonDrawn(*ui, "Sound").rect.x, 20.0f);

    // Back to an earlier page: the pages move right.
    ASSERT_TRUE(ui->setData("nav.page", std::string("home")));
    ui->update(0.2);
    const double p = referenceEase(0.42, 0, 0.58, 1, 0.5);
    EXPECT_NEAR(buttonDrawn(*ui, "Sound").rect.x, 20 + p * width, 5e-5);
    EXPECT_NEAR(buttonDrawn(*ui, "Open").rect.x, 20 - (1 - p) * width, 5e-5);
}

TEST(PageTransitions, FadeCrossesTheOpacitiesAndZoomScalesAboutTheCentre) {
    auto fade = loaded(R"(transition="fade" duration="0.5s" easing="linear")");
    ASSERT_TRUE(fade);
    ASSERT_TRUE(fade->setData("nav.page", std::string("about")));
    fade->update(0.125);
    EXPECT_NEAR(buttonDrawn(*fade, "Open").opacity, 0.75f, 1e-6f);
    EXPECT_NEAR(buttonDrawn(*fade, "Credits").opacity, 0.25f, 1e-6f);
    EXPECT_FLOAT_EQ(buttonDrawn(*fade, "Credits").rect.x, 20.0f);

    auto zoom = loaded(R"(transition="zoom" duration="1s" easing="linear")");
    ASSERT_TRUE(zoom);
    ASSERT_TRUE(zoom->setData("nav.page", std::string("settings")));
    zoom->update(0.25);
    // Forward: home comes toward the viewer (1 -> 1 + depth), settings rises from behind (1 - depth -> 1).
    const double grow = 1 + 0.25 * kZoomDepth, rise = 1 - 0.75 * kZoomDepth;
    const Drawn leaving = buttonDrawn(*zoom, "Open"), arriving = buttonDrawn(*zoom, "Sound");
    const auto about = [](double scale) { return 200 + (20 - 200) * scale; };  // x of the button, scaled about x 200
    std::printf("zoom at 0.25 s of 1 s: leaving x %.4f (reference %.4f) width %.4f, arriving x %.4f (%.4f)\n",
                leaving.rect.x, about(grow), leaving.rect.width, arriving.rect.x, about(rise));
    EXPECT_NEAR(leaving.rect.x, about(grow), 1e-4);
    EXPECT_NEAR(leaving.rect.width, 120 * grow, 1e-4);
    EXPECT_NEAR(leaving.fontSize, 16 * grow, 1e-4);
    EXPECT_NEAR(leaving.opacity, 0.75f, 1e-6f);
    EXPECT_NEAR(arriving.rect.x, about(rise), 1e-4);
    EXPECT_NEAR(arriving.opacity, 0.25f, 1e-6f);
}

TEST(PageTransitions, OnlyTheShownPageAndTheOneLeavingAreLaidOutAndDrawn) {
    auto ui = loaded(R"(transition="slide" duration="1s")");
    ASSERT_TRUE(ui);
    EXPECT_EQ(surfaces(*ui), 1u);
    ASSERT_TRUE(ui->setData("nav.page", std::string("about")));
    ui->update(0.5);
    EXPECT_EQ(surfaces(*ui), 2u) << "home leaving and about arriving";
    EXPECT_EQ(ui->frameOf("sound").value().width, 0.0f) << "the page in between is never laid out";
    ui->update(0.6);
    EXPECT_EQ(surfaces(*ui), 1u);
}

TEST(PageTransitions, NeitherPageTakesThePointerUntilTheTransitionEnds) {
    auto ui = loaded(R"(transition="slide" duration="1s" easing="linear")");
    ASSERT_TRUE(ui);
    ASSERT_EQ(ui->hitTest(80, 40), "open");
    ASSERT_TRUE(ui->setData("nav.page", std::string("about")));
    ui->update(0.5);
    // Half-way the new page's button is drawn at x 220..340 and laid out at 20..140: neither place takes a press,
    // and nor does the page leaving, drawn at -180..-60.
    EXPECT_NEAR(buttonDrawn(*ui, "Credits").rect.x, 220.0f, 1e-4f);
    for (const float x : {80.0f, 280.0f}) {
        EXPECT_EQ(ui->hitTest(x, 40), "") << "at x " << x << " mid-slide";
        EXPECT_FALSE(ui->handlePointer({PointerEvent::Type::Press, x, 40})) << "a press at x " << x << " mid-slide";
        ui->handlePointer({PointerEvent::Type::Release, x, 40});
    }
    // Nor does what lies beneath the pages: they take the press without passing it on.
    auto stacked = test::loadClean(R"(<ui width="400" height="300">
  <data><value name="nav.page" type="text" default="home"/></data>
  <stack width="fill" height="fill">
    <button id="beneath" width="fill" height="fill"/>
    <pages current="{nav.page}" width="fill" height="fill" transition="fade" duration="1s">
      <page name="home"/><page name="settings"/>
    </pages>
  </stack>
</ui>)", "stacked.xml");
    ASSERT_TRUE(stacked);
    stacked->layout({400, 300});
    EXPECT_EQ(stacked->hitTest(200, 150), "beneath") << "a page with no control there lets the pointer through";
    ASSERT_TRUE(stacked->setData("nav.page", std::string("settings")));
    stacked->update(0.5);
    EXPECT_EQ(stacked->hitTest(200, 150), "") << "mid-fade the pages take the pointer themselves";
    stacked->update(0.5);
    EXPECT_EQ(stacked->hitTest(200, 150), "beneath");

    const Result<bool> clicked = ui->click("credits");
    ASSERT_FALSE(clicked);
    EXPECT_NE(clicked.error().find("'credits' is on pages changing page, which take no pointer until the transition "
                                   "ends"), std::string::npos) << clicked.error();
    ui->update(0.5);
    EXPECT_EQ(ui->hitTest(80, 40), "credits") << "the transition over, the new page takes the pointer";
}

// Going back while a slide runs turns it round where it is: the pages retrace their way along the same curve
// (ease, which is not symmetric, so a transition restarted or mirrored would land elsewhere) and arrive when as
// long has passed going back as going forward.
TEST(PageTransitions, GoingBackMidTransitionReversesFromWhereThePagesAre) {
    auto ui = loaded(R"(transition="slide" duration="400ms" easing="ease")");
    ASSERT_TRUE(ui);
    const double width = 400;
    const auto homeAt = [&](double t) { return 20 - referenceEase(0.25, 0.1, 0.25, 1, t / 0.4) * width; };
    const auto settingsAt = [&](double t) { return 20 + (1 - referenceEase(0.25, 0.1, 0.25, 1, t / 0.4)) * width; };
    ASSERT_TRUE(ui->setData("nav.page", std::string("settings")));
    ui->update(0.1);
    ASSERT_NEAR(buttonDrawn(*ui, "Open").rect.x, homeAt(0.1), 5e-4);
    ASSERT_TRUE(ui->setData("nav.page", std::string("home")));
    double worst = 0.0, back = 0.0;
    for (const double t : {0.0, 0.03, 0.06, 0.09}) {  // seconds since going back: forward time 0.1 - t
        ui->update(t - back);
        back = t;
        const Drawn home = buttonDrawn(*ui, "Open"), settings = buttonDrawn(*ui, "Sound");
        ASSERT_TRUE(home.found && settings.found) << t << " s after going back";
        std::printf("  %.2f s back: home's button at x %.3f (reference %.3f), settings' at %.3f (%.3f)\n", t,
                    home.rect.x, homeAt(0.1 - t), settings.rect.x, settingsAt(0.1 - t));
        worst = std::max({worst, std::abs(home.rect.x - homeAt(0.1 - t)), std::abs(settings.rect.x - settingsAt(0.1 - t))});
    }
    std::printf("slide reversed at 0.1 s of 0.4 s: worst position error %.3g px\n", worst);
    EXPECT_LT(worst, 5e-4);
    ui->update(0.011);
    EXPECT_FALSE(buttonDrawn(*ui, "Sound").found) << "back where it started 0.1 s after turning round";
    EXPECT_FLOAT_EQ(buttonDrawn(*ui, "Open").rect.x, 20.0f);
    ui->update(0.0);
    EXPECT_EQ(ui->hitTest(80, 40), "open");

    // Turned round twice, it goes on forward from where it is again.
    ASSERT_TRUE(ui->setData("nav.page", std::string("settings")));
    ui->update(0.2);
    ASSERT_TRUE(ui->setData("nav.page", std::string("home")));
    ui->update(0.05);
    ASSERT_TRUE(ui->setData("nav.page", std::string("settings")));
    ui->update(0.05);
    EXPECT_NEAR(buttonDrawn(*ui, "Sound").rect.x, settingsAt(0.2), 5e-4);
    EXPECT_NEAR(buttonDrawn(*ui, "Open").rect.x, homeAt(0.2), 5e-4);
}

TEST(PageTransitions, TheFocusMovesIntoTheNewPage) {
    auto ui = loaded(R"(transition="fade" duration="0.2s")");
    ASSERT_TRUE(ui);
    ui->handleKey(NavigationKey::Tab);
    ASSERT_EQ(ui->focusedId(), "open");
    ASSERT_TRUE(ui->setData("nav.page", std::string("settings")));
    ui->update(0.0);
    EXPECT_EQ(ui->focusedId(), "sound") << "the first focusable widget of the new page";
    ASSERT_TRUE(ui->setData("nav.page", std::string("about")));
    ui->update(0.1);
    EXPECT_EQ(ui->focusedId(), "credits");
}

TEST(PageTransitions, ABoundCurrentNamingNoPageIsReportedOnceAndKeepsThePage) {
    auto ui = loaded(R"(transition="slide" duration="0.2s")");
    ASSERT_TRUE(ui);
    testing::internal::CaptureStderr();
    ASSERT_TRUE(ui->setData("nav.page", std::string("setings")));
    ASSERT_TRUE(ui->setData("nav.page", std::string("home")));
    ASSERT_TRUE(ui->setData("nav.page", std::string("setings")));
    const std::string reported = testing::internal::GetCapturedStderr();
    std::printf("%s", reported.c_str());
    EXPECT_EQ(reported, "glint: <pages id=\"pages\"> keeps showing 'home': current='setings' names none of its pages "
                        "('home', 'settings', 'about'); did you mean 'settings'?\n");
    ui->update(1.0);
    EXPECT_TRUE(buttonDrawn(*ui, "Open").found);
    EXPECT_EQ(surfaces(*ui), 1u);
}

TEST(PageTransitions, AButtonSwitchesPagesBySettingTheDataWithNoCpp) {
    auto ui = test::loadClean(R"X(<ui width="400" height="300">
  <data><value name="nav.page" type="text" default="home"/><value name="count" type="number"/></data>
  <pages id="pages" current="{nav.page}" width="fill" height="fill" transition="zoom" duration="0.3s">
    <page name="home"><column>
      <button id="open" text="Open" on-click="set(nav.page, 'settings')"/>
      <button id="more" text="More" on-click="set(count, min(count + 1, 2))"/>
    </column></page>
    <page name="settings"><column><button id="back" text="Back" on-click="set(nav.page, 'home')"/></column></page>
  </pages>
</ui>)X", "pages.xml");
    ASSERT_TRUE(ui);
    ui->layout({400, 300});
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(ui->click("more"));
    EXPECT_EQ(std::get<double>(ui->data("count").value()), 2.0) << "the value is computed from the data when clicked";
    ASSERT_TRUE(ui->click("open"));
    EXPECT_EQ(std::get<std::string>(ui->data("nav.page").value()), "settings");
    ui->update(0.3);
    ui->layout({400, 300});
    EXPECT_EQ(ui->focusedId(), "back") << "a click's focus moves into the new page too";
    ASSERT_TRUE(ui->click("back"));
    EXPECT_EQ(std::get<std::string>(ui->data("nav.page").value()), "home");
}

TEST(PageTransitions, LintReportsASetActionsMistakesAtTheirColumns) {
    const std::string out = test::loadErrors(R"X(<ui>
  <data><value name="nav.page" type="text" default="home"/><value name="n" type="number"/></data>
  <column>
    <button on-click="set(nav.pge, 'settings')"/>
    <button on-click="set(nav.page, 3)"/>
    <button on-click="set(nav.page, n +)"/>
    <button on-click="set(nav.page)"/>
    <button on-click="set(item.x, 1)"/>
  </column>
  <pages transition="swipe" duration="2" easing="bouncy"><page name="a"/></pages>
</ui>)X", "case.xml");
    std::printf("%s", out.c_str());
    EXPECT_NE(out.find("case.xml:4:27: error: binding to undeclared data 'nav.pge'; did you mean 'nav.page'?"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:5:37: error: set(nav.page, ...) gives a number, and 'nav.page' is text"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:6:40: error: expected a value, found ')'"), std::string::npos);
    EXPECT_NE(out.find("case.xml:7:23: error: invalid value 'set(nav.page)' for 'on-click': expected set(PATH, VALUE)"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:8:27: error: set(...) writes declared data: expected a data path such as nav.page, "
                       "not 'item.x'"), std::string::npos);
    EXPECT_NE(out.find("case.xml:10:22: error: invalid value 'swipe' for 'transition': expected one of none, slide, "
                       "fade, zoom"), std::string::npos);
    EXPECT_NE(out.find("case.xml:10:39: error: invalid value '2' for 'duration': expected a duration"), std::string::npos);
    EXPECT_NE(out.find("case.xml:10:50: error: invalid value 'bouncy' for 'easing'"), std::string::npos);
}

}  // namespace
}  // namespace glint
