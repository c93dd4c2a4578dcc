// <glass-group>: the glass its children draw becomes one GlassGroupDraw in the frame description, with their
// captions over it; a transition on the spacing, or on a row that moves the members, moves the merge frame by
// frame; and glint lint's warnings and errors name what a group cannot do.
#include "markup_test_support.h"

#include "widgets/frame_description.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace glint {
namespace {

using test::loadClean;
using test::loadMarkup;
using test::printed;

FrameDescription frameOf(Ui& ui) {
    FrameDescription frame;
    UiInternals::prepareFrame(ui, ui.declaredSize(), 1.0f, frame);
    return frame;
}

const GlassGroupDraw* groupIn(const FrameDescription& frame) {
    for (const DrawCommand& command : frame.commands) {
        if (const auto* group = std::get_if<GlassGroupDraw>(&command)) return group;
    }
    return nullptr;
}

constexpr const char* kPair = R"(<ui width="400" height="200">
  <style selector="#pair"><transition property="spacing" duration="1s" easing="linear"/></style>
  <style selector="#group"><transition property="spacing" duration="1s" easing="linear"/></style>
  <glass-group id="group" spacing="24">
    <row id="pair" spacing="40">
      <button id="a" material="liquid-glass" text="A" width="100" height="100"/>
      <button id="b" material="liquid-glass" text="B" width="100" height="100"/>
    </row>
  </glass-group>
</ui>)";

TEST(GlassGroupMarkup, ChildrensGlassIsOneMergedDrawWithTheirCaptionsOverIt) {
    auto ui = loadClean(kPair);
    ASSERT_TRUE(ui);
    const FrameDescription frame = frameOf(*ui);
    ASSERT_EQ(frame.commands.size(), 3u);
    const GlassGroupDraw* group = std::get_if<GlassGroupDraw>(&frame.commands[0]);
    ASSERT_NE(group, nullptr);
    EXPECT_EQ(group->spacing, 24.0f);
    ASSERT_EQ(group->members.size(), 2u);
    EXPECT_EQ(group->members[0].rect, (Rect{0, 0, 100, 100}));
    EXPECT_EQ(group->members[1].rect, (Rect{140, 0, 100, 100}));
    EXPECT_GT(group->members[0].material.thickness, 0.0f);  // liquid glass's lens
    ASSERT_TRUE(std::holds_alternative<TextRun>(frame.commands[1]));
    EXPECT_EQ(std::get<TextRun>(frame.commands[1]).text, "A");
    EXPECT_EQ(std::get<TextRun>(frame.commands[2]).text, "B");
    // The bounds reach the spacing past the members, where the merged shape may bulge.
    EXPECT_EQ(glassGroupBounds(*group), (Rect{-24, -24, 288, 148}));
}

TEST(GlassGroupMarkup, ALoneGlassAndOpaqueWidgetsDrawAsTheyWould) {
    auto ui = loadMarkup(R"(<ui width="400" height="200">
  <glass-group spacing="24"><row spacing="8">
    <button material="liquid-glass" width="100" height="100"/>
    <button material="chrome" width="100" height="100"/>
  </row></glass-group>
</ui>)").ui;
    ASSERT_TRUE(ui);
    const FrameDescription frame = frameOf(*ui);
    EXPECT_EQ(groupIn(frame), nullptr);
    ASSERT_EQ(frame.commands.size(), 2u);
    EXPECT_GT(std::get<LitSurface>(frame.commands[0]).material.transmission, 0.0f);
    EXPECT_EQ(std::get<LitSurface>(frame.commands[1]).material.transmission, 0.0f);
}

TEST(GlassGroupMarkup, ATransitionOnTheRowMovesTheMembersTogether) {
    auto ui = loadClean(kPair);
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->setProperty("pair", "spacing", "0"));
    ui->update(0.25);
    const FrameDescription quarter = frameOf(*ui);
    ASSERT_NE(groupIn(quarter), nullptr);
    EXPECT_NEAR(groupIn(quarter)->members[1].rect.x, 130.0f, 1e-3f);
    ui->update(0.75);
    const FrameDescription end = frameOf(*ui);
    ASSERT_NE(groupIn(end), nullptr);
    EXPECT_NEAR(groupIn(end)->members[1].rect.x, 100.0f, 1e-3f);
}

TEST(GlassGroupMarkup, ATransitionOnTheSpacingMovesTheMerge) {
    auto ui = loadClean(kPair);
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->setProperty("group", "spacing", "64"));
    ui->update(0.5);
    const FrameDescription half = frameOf(*ui);
    ASSERT_NE(groupIn(half), nullptr);
    EXPECT_NEAR(groupIn(half)->spacing, 44.0f, 1e-3f);
}

TEST(GlassGroupMarkup, NoCapOnMembers) {
    std::string buttons;
    for (int i = 0; i < 300; ++i) buttons += "<button material=\"frosted-glass\" width=\"4\" height=\"4\"/>";
    auto ui = loadClean("<ui width=\"1600\" height=\"100\"><glass-group spacing=\"2\"><row>" + buttons +
                        "</row></glass-group></ui>");
    ASSERT_TRUE(ui);
    const FrameDescription frame = frameOf(*ui);
    ASSERT_NE(groupIn(frame), nullptr);
    EXPECT_EQ(groupIn(frame)->members.size(), 300u);
}

TEST(GlassGroupMarkup, LintWarnsAtAnOpaqueSurfaceThatLiesOnNoGlassOfTheGroup) {
    const UiLoadResult loaded = loadMarkup(R"(<ui width="400" height="200">
  <glass-group spacing="24"><row spacing="8">
    <button material="liquid-glass" width="100" height="100"/>
    <button material="chrome" width="100" height="100"/>
    <glass-panel material="liquid-glass" width="100" height="100"><toggle/></glass-panel>
  </row></glass-group>
</ui>)", "group.xml");
    const std::string out = printed(loaded.diagnostics);
    ASSERT_EQ(loaded.diagnostics.size(), 1u) << out;
    EXPECT_EQ(out.substr(0, out.find('\n')),
              "group.xml:4:5: warning: <button> in a <glass-group> is 'chrome', not glass: it is drawn on its own, not "
              "merged with the group's glass");
}

TEST(GlassGroupMarkup, LintWarnsAtGlassOfAnotherMaterialThanTheGroupsFirst) {
    const UiLoadResult loaded = loadMarkup(R"(<ui width="400" height="200">
  <glass-group spacing="24"><row spacing="8">
    <button material="liquid-glass" width="100" height="100"/>
    <button material="liquid-glass" width="100" height="100"/>
    <button material="frosted-glass" width="100" height="100"/>
  </row></glass-group>
</ui>)", "mixed.xml");
    const std::string out = printed(loaded.diagnostics);
    ASSERT_EQ(loaded.diagnostics.size(), 1u) << out;
    EXPECT_EQ(out.substr(0, out.find('\n')),
              "mixed.xml:5:5: warning: <button> in a <glass-group> is 'frosted-glass': the group's merged glass is "
              "drawn in its first glass's material, 'liquid-glass'");
}

TEST(GlassGroupMarkup, ANegativeSpacingIsAnError) {
    const UiLoadResult loaded =
        loadMarkup(R"(<ui><glass-group spacing="-4"><button material="liquid-glass"/></glass-group></ui>)", "bad.xml");
    const std::string out = printed(loaded.diagnostics);
    ASSERT_FALSE(loaded.diagnostics.empty());
    EXPECT_NE(out.find("bad.xml:1:27: error:"), std::string::npos) << out;
    EXPECT_NE(out.find("spacing"), std::string::npos) << out;
}

}  // namespace
}  // namespace glint
