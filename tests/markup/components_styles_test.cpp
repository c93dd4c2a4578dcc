// Components (parameters, defaults, slots, nesting) and styles (selectors, specificity, states from styles).
#include "markup_test_support.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

using test::loadClean;

TEST(Components, ArgumentsReplaceParametersAndDefaultsFillTheRest) {
    auto ui = loadClean(R"(<ui>
  <component name="Card">
    <param name="title"/>
    <param name="accent" default="#ff0000"/>
    <column id="card-{title}" material="plastic" tint="{accent}"><label text="Title: {title}"/></column>
  </component>
  <Card title="audio"/>
  <Card title="video" accent="#0000ff"/>
</ui>)");
    ASSERT_TRUE(ui);
    const Widget& audio = *UiInternals::tree(*ui).root.children.at(0);
    const Widget& video = *UiInternals::tree(*ui).root.children.at(1);
    EXPECT_EQ(audio.id, "card-audio");
    EXPECT_EQ(audio.children.at(0)->text, "Title: audio");
    ASSERT_TRUE(audio.tint && video.tint);
    EXPECT_FLOAT_EQ(audio.tint->r, 1.0f);
    EXPECT_FLOAT_EQ(video.tint->b, 1.0f);
    EXPECT_FLOAT_EQ(video.tint->r, 0.0f);
}

TEST(Components, AnArgumentCanBeABindingAndSlotsTakeTheInstanceChildren) {
    auto ui = loadClean(R"(<ui>
  <data><value name="player.volume" type="number" default="0.25"/></data>
  <component name="Panel"><param name="level"/>
    <column><slider id="level" value="{level}"/><slot/></column>
  </component>
  <component name="Outer"><Panel level="{player.volume}"><button id="inner"/></Panel></component>
  <Outer/>
</ui>)");
    ASSERT_TRUE(ui);
    const Widget& column = *UiInternals::tree(*ui).root.children.at(0);
    ASSERT_EQ(column.children.size(), 2u);
    EXPECT_FLOAT_EQ(column.children[0]->value, 0.25f);  // the model's value, shown at load
    EXPECT_EQ(column.children[1]->id, "inner");
    ASSERT_EQ(UiInternals::tree(*ui).behaviour.bindings.size(), 1u);
    EXPECT_EQ(UiInternals::tree(*ui).behaviour.bindings[0].path, "player.volume");
    EXPECT_TRUE(UiInternals::tree(*ui).behaviour.bindings[0].twoWay);
}

TEST(Components, ParametersAreOperandsOfTheBodysExpressions) {
    auto ui = loadClean(R"(<ui>
  <data><value name="audio.volume" type="number" default="0.62"/></data>
  <component name="Meter"><param name="label"/><param name="level"/><param name="floor" default="0.2"/>
    <label id="{label}" text="{label}: {level * 100:1} % of {'it' + label}" opacity="{clamp(level, floor, 1)}"/>
  </component>
  <column><Meter label="Volume" level="{audio.volume}"/><Meter label="Fixed" level="0.1" floor="0"/></column>
</ui>)");
    ASSERT_TRUE(ui);
    UiTree& tree = UiInternals::tree(*ui);
    const Widget& volume = test::widgetById(tree.root, "Volume");
    EXPECT_EQ(volume.text, "Volume: 62 % of itVolume");
    EXPECT_FLOAT_EQ(volume.opacity, 0.62f);
    const Widget& fixed = test::widgetById(tree.root, "Fixed");
    EXPECT_EQ(fixed.text, "Fixed: 10 % of itFixed");
    EXPECT_FLOAT_EQ(fixed.opacity, 0.1f);
    ASSERT_TRUE(ui->setData("audio.volume", 0.1).ok());
    EXPECT_EQ(volume.text, "Volume: 10 % of itVolume");
    EXPECT_FLOAT_EQ(volume.opacity, 0.2f);  // held at the default floor
}

TEST(Components, ChildrenWithoutASlotAreAnError) {
    const UiLoadResult result = test::loadMarkup(
        "<ui>\n  <component name=\"Card\"><button/></component>\n  <Card><label/></Card>\n</ui>");
    EXPECT_EQ(test::printed(result.diagnostics),
              "case.xml:3:3: error: <Card> takes no child elements: its component has no <slot/>\n"
              "   <Card><label/></Card>\n"
              "   ^\n");
}

// A mistake in a component's body (a parameter's default included) is reported once, where it is written, with a
// note at the first instance that shows it; a mistake in an instance's own arguments is the instance's, with no note.
TEST(Components, ManyInstancesOfAComponentErrorReportItOnceNamingTheFirst) {
    const UiLoadResult result = test::loadMarkup(
        "<ui>\n  <component name=\"Card\"><param name=\"b\" default=\"flat\"/><button bevel=\"rond\" bevel-width=\"{b}\"/>"
        "</component>\n  <Card/><Card/>\n  <Card b=\"wide\"/>\n</ui>");
    EXPECT_EQ(test::printed(result.diagnostics),
              "case.xml:2:51: error: invalid value 'flat' for 'bevel-width': expected a number of pixels from 0 to 4096 "
              "(such as 12 or 12px)\n"
              "   <component name=\"Card\"><param name=\"b\" default=\"flat\"/><button bevel=\"rond\" "
              "bevel-width=\"{b}\"/></component>\n"
              "                                                   ^\n"
              "case.xml:3:3: note: in the <Card> used here\n"
              "   <Card/><Card/>\n"
              "   ^\n"
              "case.xml:2:73: error: invalid value 'rond' for 'bevel': expected one of flat, round, chamfer; did you "
              "mean 'round'?\n"
              "   <component name=\"Card\"><param name=\"b\" default=\"flat\"/><button bevel=\"rond\" "
              "bevel-width=\"{b}\"/></component>\n"
              "                                                                         ^\n"
              "case.xml:3:3: note: in the <Card> used here\n"
              "   <Card/><Card/>\n"
              "   ^\n"
              "case.xml:4:12: error: invalid value 'wide' for 'bevel-width': expected a number of pixels from 0 to 4096 "
              "(such as 12 or 12px)\n"
              "   <Card b=\"wide\"/>\n"
              "            ^\n");
}

TEST(Styles, IdBeatsClassBeatsElementAndTheElementsOwnAttributeBeatsAll) {
    auto ui = loadClean(R"(<ui>
  <style selector="#play" corner-radius="30"/>
  <style selector=".round" corner-radius="20" bevel-width="4"/>
  <style selector="button" corner-radius="10" bevel-width="2" curvature="0.1"/>
  <style selector="button" curvature="0.2"/>
  <button id="play" class="round"/>
  <button id="other" class="round" bevel-width="9"/>
  <button id="plain"/>
</ui>)");
    ASSERT_TRUE(ui);
    const auto& buttons = UiInternals::tree(*ui).root.children;
    EXPECT_FLOAT_EQ(buttons[0]->shape.cornerRadius, 30.0f);  // id
    EXPECT_FLOAT_EQ(buttons[0]->shape.bevelWidth, 4.0f);     // class over element
    EXPECT_FLOAT_EQ(buttons[0]->shape.curvature, 0.2f);      // the later of two equal rules
    EXPECT_FLOAT_EQ(buttons[1]->shape.cornerRadius, 20.0f);
    EXPECT_FLOAT_EQ(buttons[1]->shape.bevelWidth, 9.0f);     // own attribute
    EXPECT_FLOAT_EQ(buttons[2]->shape.cornerRadius, 10.0f);
}

// An attribute written in a component's body is the widget's own, whether its value is written out or comes from
// a parameter, given or defaulted: it beats every style. What the body leaves out, a style sets.
TEST(Styles, AComponentsBodyAttributesBeatClassStylesEvenFromAParameterDefault) {
    auto ui = loadClean(R"(<ui>
  <style selector=".card-title" font-size="30" opacity="0.5"/>
  <component name="Card"><param name="tag"/><param name="size" default="14"/>
    <label id="{tag}" class="card-title" font-size="{size}"/>
  </component>
  <column><Card tag="defaulted"/><Card tag="given" size="20"/></column>
</ui>)");
    ASSERT_TRUE(ui);
    UiTree& tree = UiInternals::tree(*ui);
    const Widget& defaulted = test::widgetById(tree.root, "defaulted");
    const Widget& given = test::widgetById(tree.root, "given");
    EXPECT_FLOAT_EQ(defaulted.fontSize, 14.0f);
    EXPECT_FLOAT_EQ(given.fontSize, 20.0f);
    EXPECT_FLOAT_EQ(defaulted.opacity, 0.5f);  // left out of the body: the style's
}

TEST(Styles, CompoundSelectorsNeedEveryPartAndListsApplyToEach) {
    auto ui = loadClean(R"(<ui>
  <style selector="button.primary.large" opacity="0.5"/>
  <style selector="label, toggle" visible="false"/>
  <button id="a" class="large primary"/>
  <button id="b" class="primary"/>
  <label/>
  <toggle/>
</ui>)");
    ASSERT_TRUE(ui);
    const auto& w = UiInternals::tree(*ui).root.children;
    EXPECT_FLOAT_EQ(w[0]->opacity, 0.5f);
    EXPECT_FLOAT_EQ(w[1]->opacity, 1.0f);
    EXPECT_FALSE(w[2]->visible);
    EXPECT_FALSE(w[3]->visible);
}

TEST(Styles, StatesAndTransitionsFromAStyleMergeWithTheWidgetsOwn) {
    auto ui = loadClean(R"(<ui>
  <style selector="button">
    <state name="pressed" opacity="0.8" curvature="0.5"/>
    <transition property="opacity" duration="1s"/>
  </style>
  <button id="b">
    <state name="pressed" opacity="0.6"/>
    <transition property="opacity" duration="200ms" easing="linear"/>
  </button>
</ui>)");
    ASSERT_TRUE(ui);
    UiTree& tree = UiInternals::tree(*ui);
    Widget& button = *tree.root.children.at(0);
    const WidgetBehaviour& behaviour = tree.behaviour.widgets.at(button.key);
    ASSERT_EQ(behaviour.states.size(), 1u);
    EXPECT_EQ(behaviour.states[0].overrides.size(), 2u);
    ASSERT_EQ(behaviour.transitions.size(), 1u);
    EXPECT_DOUBLE_EQ(behaviour.transitions[0].durationSeconds, 0.2);
    setInteractionState(tree, button, "pressed", true);
    advanceTime(tree, 1.0);
    EXPECT_FLOAT_EQ(button.opacity, 0.6f);
    EXPECT_FLOAT_EQ(button.shape.curvature, 0.5f);
}

TEST(Styles, InvalidSelectorIsAnErrorAtTheSelector) {
    const UiLoadResult result = test::loadMarkup("<ui>\n  <style selector=\"buton.x\" opacity=\"1\"/>\n</ui>");
    EXPECT_EQ(test::printed(result.diagnostics),
              "case.xml:2:20: error: invalid value 'buton.x' for 'selector': 'buton' is not a widget element; did you "
              "mean 'button'?\n"
              "   <style selector=\"buton.x\" opacity=\"1\"/>\n"
              "                    ^\n");
}

}  // namespace
}  // namespace glint
