// Expressions in bindings as a loaded UI runs them: values follow their inputs, are computed again only when an
// input changes (counted), move through the target property's transition, interpolate into text, and drive
// booleans such as visible and enabled. The messages for wrong expressions are in diagnostics_test.cpp.
#include "markup_test_support.h"

#include "widgets/bindings.h"
#include "widgets/transitions.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

const Binding& bindingOf(const UiTree& tree, std::string_view id, std::string_view property) {
    for (const Binding& binding : tree.behaviour.bindings) {
        const Widget* widget = tree.widgets.find(binding.widget);
        if (widget && widget->id == id && binding.property->name == property) return binding;
    }
    throw std::runtime_error("no binding of " + std::string(id) + "." + std::string(property));
}

TEST(ExpressionBindings, AValueIsComputedAgainOnlyWhenOneOfItsInputsChanges) {
    auto ui = test::loadClean(R"(<ui>
  <data>
    <value name="a" type="number" default="1"/>
    <value name="b" type="number" default="2"/>
    <value name="other" type="number" default="0"/>
  </data>
  <label id="sum" text="{a + b}"/>
  <label id="twice" text="{a * a}"/>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    DataModel& model = *tree.behaviour.model;
    const Widget& sum = test::widgetById(tree.root, "sum");
    const std::uint64_t& sums = *bindingOf(tree, "sum", "text").evaluations;
    const std::uint64_t& squares = *bindingOf(tree, "twice", "text").evaluations;
    EXPECT_EQ(sum.text, "3");
    EXPECT_EQ(sums, 1u);  // shown once when the UI loads
    model.set("other", 5.0);
    EXPECT_EQ(sums, 1u);  // not an input
    model.set("a", 5.0);
    EXPECT_EQ(sum.text, "7");
    EXPECT_EQ(sums, 2u);
    EXPECT_EQ(squares, 2u);  // 'a' twice in one expression is one input, computed once per change
    model.set("a", 5.0);     // the same value: no change, nothing computed
    EXPECT_EQ(sums, 2u);
    model.set("b", 3.0);
    EXPECT_EQ(sum.text, "8");
    EXPECT_EQ(sums, 3u);
    EXPECT_EQ(squares, 2u);
    ASSERT_TRUE(ui->setData("a", 6).ok());
    ASSERT_TRUE(ui->setData("b", 2).ok());
    EXPECT_EQ(sum.text, "8");
    EXPECT_EQ(sums, 5u);
    std::printf("evaluations of {a + b} after load and 4 changes of its inputs, 1 of another path: %llu\n",
                static_cast<unsigned long long>(sums));
}

TEST(ExpressionBindings, ABooleanExpressionShowsAButtonOnlyWhilePlaying) {
    auto ui = test::loadClean(R"(<ui>
  <data>
    <value name="player.playing" type="boolean"/>
    <value name="player.muted" type="boolean"/>
    <value name="form.name" type="text"/>
  </data>
  <button id="pause" text="Pause" visible="{player.playing &amp;&amp; !player.muted}"/>
  <button id="submit" text="Sign in" enabled="{form.name != ''}"/>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    DataModel& model = *tree.behaviour.model;
    const Widget& pause = test::widgetById(tree.root, "pause");
    const Widget& submit = test::widgetById(tree.root, "submit");
    EXPECT_FALSE(pause.visible);
    EXPECT_FALSE(submit.enabled);
    model.set("player.playing", true);
    EXPECT_TRUE(pause.visible);
    model.set("player.muted", true);
    EXPECT_FALSE(pause.visible);
    model.set("form.name", std::string("ada"));
    EXPECT_TRUE(submit.enabled);
}

TEST(ExpressionBindings, AChangedValueMovesThroughTheTargetsTransition) {
    auto ui = test::loadClean(R"(<ui>
  <data><value name="playing" type="boolean" default="true"/></data>
  <button id="b" opacity="{playing ? 1 : 0.2}">
    <transition property="opacity" duration="100ms" easing="linear"/>
  </button>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    EXPECT_FLOAT_EQ(b.opacity, 1.0f);  // the first value is shown at once
    EXPECT_FALSE(isAnimating(tree));
    tree.behaviour.model->set("playing", false);
    EXPECT_TRUE(isAnimating(tree));
    advanceTime(tree, 0.05);
    std::printf("opacity at 50 ms of 100 ms from 1 to 0.2: %.6f (expected 0.6)\n", b.opacity);
    EXPECT_NEAR(b.opacity, 0.6f, 1e-5f);
    advanceTime(tree, 0.06);
    EXPECT_FLOAT_EQ(b.opacity, 0.2f);
    EXPECT_FALSE(isAnimating(tree));
}

TEST(ExpressionBindings, TextInterpolatesValuesWithTheirFormats) {
    auto ui = test::loadClean(R"(<ui>
  <data>
    <value name="car.speed" type="number" default="88"/>
    <value name="thermo.target" type="number" default="21.5"/>
    <value name="track.position" type="number" default="222"/>
    <value name="player.volume" type="number" default="0.62"/>
  </data>
  <label id="speed" text="{car.speed} km/h"/>
  <label id="target" text="{thermo.target:0.1} °C"/>
  <label id="time" text="{track.position:m:ss} / {format(track.position * 2, 'm:ss')}"/>
  <label id="volume" text="{player.volume * 100:1} %"/>
  <label id="braces" text="{{not a binding}}"/>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    EXPECT_EQ(test::widgetById(tree.root, "speed").text, "88 km/h");
    EXPECT_EQ(test::widgetById(tree.root, "target").text, "21.5 °C");
    EXPECT_EQ(test::widgetById(tree.root, "time").text, "3:42 / 7:24");
    EXPECT_EQ(test::widgetById(tree.root, "volume").text, "62 %");
    EXPECT_EQ(test::widgetById(tree.root, "braces").text, "{not a binding}");
    ASSERT_TRUE(ui->setData("car.speed", 120.25).ok());
    ASSERT_TRUE(ui->setData("thermo.target", 19).ok());
    EXPECT_EQ(test::widgetById(tree.root, "speed").text, "120.25 km/h");
    EXPECT_EQ(test::widgetById(tree.root, "target").text, "19.0 °C");
}

TEST(ExpressionBindings, APlainPathStaysTwoWayAndAnExpressionIsOneWay) {
    auto ui = test::loadClean(R"(<ui>
  <data><value name="v" type="number" default="0.25"/></data>
  <slider id="s" value="{v}"/>
  <label id="l" opacity="{1 - v}"/>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    EXPECT_TRUE(bindingOf(tree, "s", "value").twoWay);
    EXPECT_EQ(bindingOf(tree, "s", "value").path, "v");
    EXPECT_FALSE(bindingOf(tree, "l", "opacity").twoWay);
    EXPECT_TRUE(applyUserInput(tree, test::widgetById(tree.root, "s"), "value", 0.75f));
    EXPECT_EQ(*tree.behaviour.model->find("v"), DataValue(0.75));
    EXPECT_FLOAT_EQ(test::widgetById(tree.root, "l").opacity, 0.25f);
}

}  // namespace
}  // namespace glint
