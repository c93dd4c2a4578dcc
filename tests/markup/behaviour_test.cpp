// The runtime side of the markup: interaction states, transitions and easing, data bindings both ways, events
// dispatched to handlers registered by name, and the widget keys they find widgets by.
#include "markup_test_support.h"

#include "widgets/easing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace glint {
namespace {

using test::loadClean;

TEST(States, OverridesApplyWhileOnAndTheBaseReturnsWhenOff) {
    auto ui = loadClean(R"(<ui><button id="b" opacity="0.9" curvature="0.3">
  <state name="pressed" opacity="0.5" curvature="0"/>
</button></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    EXPECT_TRUE(setInteractionState(tree, b, "pressed", true));
    EXPECT_FLOAT_EQ(b.opacity, 0.5f);
    EXPECT_FLOAT_EQ(b.shape.curvature, 0.0f);
    EXPECT_TRUE(isInteractionStateOn(tree, b, InteractionState::Pressed));
    setInteractionState(tree, b, "pressed", false);
    EXPECT_FLOAT_EQ(b.opacity, 0.9f);
    EXPECT_FLOAT_EQ(b.shape.curvature, 0.3f);
    EXPECT_FALSE(setInteractionState(tree, b, "squeezed", true));
}

TEST(States, DisabledWinsOverPressedAndFollowsEnabled) {
    auto ui = loadClean(R"(<ui>
  <data><value name="allowed" type="boolean" default="false"/></data>
  <button id="b" enabled="{allowed}">
    <state name="pressed" opacity="0.5"/>
    <state name="disabled" opacity="0.2"/>
  </button>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    EXPECT_FLOAT_EQ(b.opacity, 0.2f);  // disabled from the start: the bound value is false
    setInteractionState(tree, b, "pressed", true);
    EXPECT_FLOAT_EQ(b.opacity, 0.2f);
    tree.behaviour.model->set("allowed", true);
    advanceTime(tree, 1.0);
    EXPECT_FALSE(isInteractionStateOn(tree, b, InteractionState::Disabled));
    EXPECT_FLOAT_EQ(b.opacity, 0.5f);  // still pressed
}

TEST(Transitions, LinearTransitionIsHalfwayAtHalfTheDurationAndExactAtTheEnd) {
    auto ui = loadClean(R"(<ui><button id="b">
  <state name="hovered" opacity="0"/>
  <transition property="opacity" duration="100ms" easing="linear"/>
</button></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    setInteractionState(tree, b, "hovered", true);
    EXPECT_FLOAT_EQ(b.opacity, 1.0f);  // nothing moves until time passes
    EXPECT_TRUE(isAnimating(tree));
    advanceTime(tree, 0.05);
    std::printf("opacity at 50 ms of 100 ms: %.6f (expected 0.5)\n", b.opacity);
    EXPECT_NEAR(b.opacity, 0.5f, 1e-5f);
    advanceTime(tree, 0.06);
    EXPECT_FLOAT_EQ(b.opacity, 0.0f);
    EXPECT_FALSE(isAnimating(tree));
}

TEST(Transitions, ReversingMidwayStartsFromWhatIsShownAndDelayHolds) {
    auto ui = loadClean(R"(<ui><button id="b">
  <state name="pressed" opacity="0"/>
  <transition property="opacity" duration="1s" easing="linear" delay="500ms"/>
</button></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    setInteractionState(tree, b, "pressed", true);
    advanceTime(tree, 0.4);
    EXPECT_FLOAT_EQ(b.opacity, 1.0f);  // still in the delay
    advanceTime(tree, 0.6);            // 0.5 s into a 1 s fade
    EXPECT_NEAR(b.opacity, 0.5f, 1e-5f);
    setInteractionState(tree, b, "pressed", false);
    advanceTime(tree, 1.0);  // delay, then halfway back from 0.5
    EXPECT_NEAR(b.opacity, 0.75f, 1e-5f);
}

TEST(Transitions, ColoursBlendPerChannel) {
    auto ui = loadClean(R"(<ui><label id="l" color="#000000">
  <state name="hovered" color="#ffffff"/>
  <transition property="color" duration="1s" easing="linear"/>
</label></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& l = test::widgetById(tree.root, "l");
    setInteractionState(tree, l, "hovered", true);
    advanceTime(tree, 0.25);
    EXPECT_NEAR(l.textColor.r, 0.25f, 1e-5f);
    EXPECT_NEAR(l.textColor.b, 0.25f, 1e-5f);
}

TEST(Easing, NamedCurvesMatchCssAtKnownPoints) {
    // Reference values of the CSS curves at t = 0.5, computed by solving the Bezier in double precision.
    struct Point {
        const char* name;
        float expected;
    };
    for (const Point& p : {Point{"linear", 0.5f}, Point{"ease", 0.8024033f}, Point{"ease-in", 0.3153568f},
                           Point{"ease-out", 0.6846432f}, Point{"ease-in-out", 0.5f}}) {
        const float measured = easedProgress(*parseEasing(p.name), 0.5f);
        std::printf("%-12s at 0.5: %.7f (reference %.7f)\n", p.name, measured, p.expected);
        EXPECT_NEAR(measured, p.expected, 2e-5f) << p.name;
    }
    const Easing curve = *parseEasing("cubic-bezier(0.1, 0.7, 1.0, 0.1)");
    float previous = 0.0f;
    for (int i = 0; i <= 100; ++i) {
        const float x = static_cast<float>(i) / 100.0f;
        const float y = easedProgress(curve, x);
        EXPECT_GE(y, previous - 1e-6f) << "this curve rises everywhere; fell at " << x;
        previous = y;
    }
    EXPECT_FLOAT_EQ(easedProgress(curve, 0.0f), 0.0f);
    EXPECT_FLOAT_EQ(easedProgress(curve, 1.0f), 1.0f);
    for (const char* bad : {"cubic-bezier(0,0,1)", "cubic-bezier(0,0,1,1,1)", "cubic-bezier(-0.1,0,1,1)",
                            "cubic-bezier(0, 0, 1, 1", "Linear", "ease in", ""}) {
        EXPECT_FALSE(parseEasing(bad)) << "accepted '" << bad << "'";
    }
}

TEST(Bindings, PropertiesFollowTheModelAndUserInputFlowsBack) {
    auto ui = loadClean(R"(<ui>
  <data>
    <value name="player.volume" type="number" default="0.3"/>
    <value name="player.muted" type="boolean"/>
    <value name="player.title" type="text" default="Track"/>
  </data>
  <slider id="volume" value="{player.volume}" on-change="volumeChanged"/>
  <toggle id="mute" checked="{player.muted}"/>
  <label id="title" text="{player.title}" opacity="{player.volume}"/>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    DataModel& model = *tree.behaviour.model;
    Widget& volume = test::widgetById(tree.root, "volume");
    Widget& title = test::widgetById(tree.root, "title");
    EXPECT_FLOAT_EQ(volume.value, 0.3f);
    EXPECT_FLOAT_EQ(title.opacity, 0.3f);
    model.set("player.title", std::string("Another"));
    EXPECT_EQ(title.text, "Another");

    int changes = 0;
    tree.behaviour.handlers->registerHandler("volumeChanged", [&](const Event& e) {
        ++changes;
        EXPECT_EQ(e.name, "change");
        EXPECT_EQ(&e.widget, &volume);
    });
    EXPECT_TRUE(applyUserInput(tree, volume, "value", 0.8f));
    EXPECT_EQ(changes, 1);
    EXPECT_EQ(*model.find("player.volume"), DataValue(static_cast<double>(0.8f)));
    EXPECT_FLOAT_EQ(title.opacity, 0.8f);  // the one-way binding of the same value follows
    EXPECT_TRUE(applyUserInput(tree, test::widgetById(tree.root, "mute"), "checked", true));
    EXPECT_EQ(*model.find("player.muted"), DataValue(true));
    // One-way: a label's text does not write back.
    EXPECT_TRUE(applyUserInput(tree, title, "text", std::string("typed")));
    EXPECT_EQ(*model.find("player.title"), DataValue(std::string("Another")));
    EXPECT_FALSE(applyUserInput(tree, volume, "value", std::string("loud")));
}

TEST(Bindings, BoundValueBeneathAnActiveStateLandsWhenTheStateEnds) {
    auto ui = loadClean(R"(<ui>
  <data><value name="o" type="number" default="0.9"/></data>
  <button id="b" opacity="{o}"><state name="pressed" opacity="0.1"/></button>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    setInteractionState(tree, b, "pressed", true);
    tree.behaviour.model->set("o", 0.6);
    EXPECT_FLOAT_EQ(b.opacity, 0.1f);
    setInteractionState(tree, b, "pressed", false);
    EXPECT_FLOAT_EQ(b.opacity, 0.6f);
}

TEST(Bindings, ModelValuesAreClampedToThePropertyRange) {
    auto ui = loadClean(R"(<ui><data><value name="o" type="number" default="7"/></data><button id="b" opacity="{o}"/></ui>)");
    EXPECT_FLOAT_EQ(test::widgetById(UiInternals::tree(*ui).root, "b").opacity, 1.0f);
}

TEST(Events, DispatchCallsTheHandlerNamedInMarkupOnlyWhenRegisteredAndEnabled) {
    auto ui = loadClean(R"(<ui><button id="play" on-click="play"/><button id="off" enabled="false" on-click="play"/>
<button id="none"/></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& play = test::widgetById(tree.root, "play");
    EXPECT_FALSE(dispatch(tree, play, "click"));  // nothing registered yet
    std::vector<std::string> calls;
    tree.behaviour.handlers->registerHandler("play", [&](const Event& e) { calls.push_back(e.widget.id); });
    EXPECT_TRUE(dispatch(tree, play, "click"));
    EXPECT_FALSE(dispatch(tree, test::widgetById(tree.root, "off"), "click"));
    EXPECT_FALSE(dispatch(tree, test::widgetById(tree.root, "none"), "click"));
    EXPECT_FALSE(dispatch(tree, play, "change"));
    EXPECT_EQ(calls, std::vector<std::string>{"play"});
    EXPECT_TRUE(tree.behaviour.handlers->unregisterHandler("play"));
    EXPECT_FALSE(dispatch(tree, play, "click"));
}

TEST(DataModel, TypedValuesNotifyObserversOnceForEachChange) {
    DataModel model;
    model.declare("a", 1.0);
    std::vector<double> seen;
    const auto id = model.observe("a", [&](const DataValue& v) { seen.push_back(std::get<double>(v)); });
    EXPECT_TRUE(model.set("a", 2.0));
    EXPECT_TRUE(model.set("a", 2.0));  // the same value tells nobody
    EXPECT_FALSE(model.set("a", true));
    EXPECT_FALSE(model.set("b", 1.0));
    model.declare("a", 5.0);           // redeclaring with the same type keeps the value
    EXPECT_EQ(*model.find("a"), DataValue(2.0));
    model.unobserve(id);
    model.set("a", 3.0);
    EXPECT_EQ(seen, std::vector<double>{2.0});
    model.declare("a", std::string("now text"));
    EXPECT_EQ(typeOf(*model.find("a")), DataType::Text);
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// Behaviours and bindings hold a widget's key, not its address: the key must find the widget, differ from every
// other widget's, and be the same when the same markup is built again (a reload).
TEST(WidgetKeys, EachWidgetHasItsOwnKeyWhichTheIndexFindsAndARebuildGivesAgain) {
    const std::string markup = R"(<ui><column id="c"><button id="a"><state name="pressed" opacity="0.5"/></button>
<row id="r"><label id="l" text="x"/><slider id="s"/></row></column><toggle id="t"/></ui>)";
    auto firstUi = loadClean(markup);
    auto secondUi = loadClean(markup);
    UiTree& first = UiInternals::tree(*firstUi);
    UiTree& second = UiInternals::tree(*secondUi);
    std::set<WidgetKey> keys;
    for (const char* id : {"c", "a", "r", "l", "s", "t"}) {
        Widget& widget = test::widgetById(first.root, id);
        EXPECT_TRUE(keys.insert(widget.key).second) << id << " shares its key " << widget.key;
        EXPECT_EQ(first.widgets.find(widget.key), &widget) << id;
        EXPECT_EQ(test::widgetById(second.root, id).key, widget.key) << id;
    }
    EXPECT_EQ(keys.count(first.root.key), 0u) << "the root shares a key";
    EXPECT_EQ(first.widgets.find(first.root.key), &first.root);
    // The state markup gave <button id="a"> is found under its key.
    EXPECT_EQ(first.behaviour.widgets.count(test::widgetById(first.root, "a").key), 1u);
}

}  // namespace
}  // namespace glint
