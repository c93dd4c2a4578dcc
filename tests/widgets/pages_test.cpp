// <pages> on a loaded UI: only the page `current` names is laid out, drawn, hit and focused (counted against the
// same markup holding that page alone), C++ switches it through the data, and a value naming no page keeps the page
// shown before.
#include <glint/Ui.h>

#include "markup/ui_internals.h"
#include "markup_loading.h"
#include "widgets/frame_description.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace glint {
namespace {

const std::string kHome = R"(<page name="home"><column spacing="10">
      <button id="open" text="Settings"/><button id="play" text="Play"/></column></page>)";
const std::string kSettings = R"(<page name="settings"><column spacing="10">
      <label id="title" text="Settings"/><toggle id="sound"/><slider id="volume"/></column></page>)";

std::string markup(const std::string& pages) {
    return R"(<ui width="400" height="300">
  <data><value name="nav.page" type="text" default="home"/></data>
  <pages id="pages" current="{nav.page}" padding="20">)" + pages + R"(</pages>
</ui>)";
}

std::size_t drawCommands(Ui& ui) {
    FrameDescription frame;
    UiInternals::prepareFrame(ui, {400, 300}, 1.0f, frame);
    return frame.commands.size();
}

std::unique_ptr<Ui> loaded(const std::string& pages) {
    auto ui = test::loadClean(markup(pages), "pages.xml");
    if (ui) ui->layout({400, 300});
    return ui;
}

UiRect frame(Ui& ui, const std::string& id) { return ui.frameOf(id).value(); }

TEST(Pages, OnlyTheCurrentPageIsLaidOutAndDrawn) {
    auto both = loaded(kHome + kSettings);
    auto homeAlone = loaded(kHome);
    auto settingsAlone = loaded(kSettings);
    ASSERT_TRUE(both && homeAlone && settingsAlone);
    const std::size_t home = drawCommands(*homeAlone), settings = drawCommands(*settingsAlone);
    std::printf("draw commands: home alone %zu, settings alone %zu\n", home, settings);
    ASSERT_NE(home, settings);
    EXPECT_EQ(drawCommands(*both), home);
    EXPECT_EQ(frame(*both, "open").x, frame(*homeAlone, "open").x);
    EXPECT_EQ(frame(*both, "volume").width, 0.0f) << "a page never shown is never laid out";

    ASSERT_TRUE(both->setData("nav.page", std::string("settings")));
    both->layout({400, 300});
    EXPECT_EQ(drawCommands(*both), settings);
    EXPECT_EQ(frame(*both, "volume").y, frame(*settingsAlone, "volume").y);
}

TEST(Pages, OnlyTheShownPageTakesTheFocusAndThePointer) {
    auto ui = loaded(kHome + kSettings);
    ASSERT_TRUE(ui);
    ui->handleKey(NavigationKey::Tab);
    EXPECT_EQ(ui->focusedId(), "open");
    ui->handleKey(NavigationKey::Tab);
    EXPECT_EQ(ui->focusedId(), "play");
    ui->handleKey(NavigationKey::Tab);
    EXPECT_EQ(ui->focusedId(), "open") << "the settings page's controls are out of the tab order";

    ASSERT_TRUE(ui->setData("nav.page", std::string("settings")));
    ui->layout({400, 300});
    const UiRect sound = frame(*ui, "sound");
    EXPECT_EQ(ui->hitTest(sound.x + 1.0f, sound.y + 1.0f), "sound");
    const UiRect open = frame(*ui, "open");
    EXPECT_NE(ui->hitTest(open.x + open.width - 1.0f, open.y + 1.0f), "open") << "the home page is not hit";
}

TEST(Pages, AValueNamingNoPageKeepsThePageShownBefore) {
    auto ui = loaded(kHome + kSettings);
    auto settingsAlone = loaded(kSettings);
    ASSERT_TRUE(ui && settingsAlone);
    ASSERT_TRUE(ui->setData("nav.page", std::string("settings")));
    ui->layout({400, 300});
    ASSERT_TRUE(ui->setData("nav.page", std::string("setings")));
    ui->layout({400, 300});
    EXPECT_EQ(drawCommands(*ui), drawCommands(*settingsAlone));
}

TEST(Pages, MistakesAreReportedAtTheirColumn) {
    const std::string text = R"(<ui width="400" height="300">
  <pages current="setings">
    <page name="home"/>
    <page name="settings"/>
    <page name="home"/>
    <button text="Not a page"/>
  </pages>
</ui>)";
    const UiLoadResult loaded = Ui::loadString(text, "bad.xml");
    std::vector<std::string> found;
    for (const Diagnostic& d : loaded.diagnostics) {
        found.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message);
    }
    const std::vector<std::string> expected = {
        "2:19: current='setings' names no <page> of this <pages>; did you mean 'settings'?",
        "5:17: <pages> has two pages named 'home'",
        "6:5: <pages> holds only <page> elements, not <button>",
    };
    EXPECT_EQ(found, expected);
}

}  // namespace
}  // namespace glint
