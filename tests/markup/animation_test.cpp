// <animation>: the value a property shows at stated times against a closed-form reference written here (the
// easing curve found by bisection on the cubic Bezier), for easing, alternate, repeat counts, a delay, keyframes
// and each kind of animatable value; what starts and stops it; and the mistakes glint lint reports.
#include "markup_test_support.h"
#include "reference_ease.h"

#include "widgets/transitions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

using test::loadClean;
using test::referenceEase;

double easeIn(double t) { return referenceEase(0.42, 0, 1, 1, t); }
double easeInOut(double t) { return referenceEase(0.42, 0, 0.58, 1, t); }

// The fraction of its iteration a CSS animation is at `seconds` in, backwards on odd iterations when it
// alternates; none during the delay and after the last iteration.
std::optional<double> referenceFraction(double seconds, double duration, double delay, double iterations, bool alternate) {
    const double active = seconds - delay;
    if (active < 0 || active >= duration * iterations) return std::nullopt;
    const double done = active / duration;
    const double iteration = std::floor(done);
    const double fraction = done - iteration;
    return alternate && static_cast<long long>(iteration) % 2 == 1 ? 1 - fraction : fraction;
}

struct Sample {
    double seconds;
    double expected;
};

// Runs the UI's clock to each stated time in one step from the last, so that the value is the closed form's
// and not an accumulation of small steps, and returns the worst error of `read` against the expectations.
template <typename Read>
double worstError(Ui& ui, const std::vector<Sample>& samples, Read read) {
    double clock = 0, worst = 0;
    for (const Sample& sample : samples) {
        ui.update(sample.seconds - clock);
        clock = sample.seconds;
        const double error = std::abs(read() - sample.expected);
        if (error > 1e-4) std::printf("  at %.3f s: %.6f, expected %.6f\n", sample.seconds, read(), sample.expected);
        worst = std::max(worst, error);
    }
    return worst;
}

TEST(Animations, EasedAlternatingRepeatedAndDelayedValuesMatchTheClosedForm) {
    auto ui = loadClean(R"(<ui><button id="b" opacity="0.9">
  <animation property="opacity" from="0.2" to="1" duration="2s" delay="0.5s" easing="ease-in-out" repeat="3"
             direction="alternate"/>
</button></ui>)");
    Widget& b = test::widgetById(UiInternals::tree(*ui).root, "b");
    std::vector<Sample> samples;
    for (double t = 0; t < 8; t += 0.37) {
        const std::optional<double> fraction = referenceFraction(t, 2, 0.5, 3, true);
        samples.push_back({t, fraction ? 0.2 + 0.8 * easeInOut(*fraction) : 0.9});
    }
    const double worst = worstError(*ui, samples, [&] { return b.opacity; });
    std::printf("opacity over 8 s (2 s, delay 0.5 s, ease-in-out, 3 alternating iterations): worst error %.3g\n", worst);
    EXPECT_LT(worst, 1.5e-7);
    EXPECT_FLOAT_EQ(b.opacity, 0.9f) << "after its last iteration the property shows its own value again";
    EXPECT_FALSE(isAnimating(UiInternals::tree(*ui)));
}

TEST(Animations, KeyframesEaseWithinEachIntervalAndALeftOutEndIsTheOwnValue) {
    // Keyframes at 0.25 and 0.75; the ends are the property's own value (lift="4"), as from and to are left out.
    auto ui = loadClean(R"(<ui><button id="b" lift="4">
  <animation property="lift" duration="4s" easing="ease-in" repeat="infinite">
    <keyframe at="0.75" value="2"/>
    <keyframe at="0.25" value="20"/>
  </animation>
</button></ui>)");
    Widget& b = test::widgetById(UiInternals::tree(*ui).root, "b");
    const auto reference = [](double t) {
        const double f = std::fmod(t, 4.0) / 4.0;
        const auto segment = [f](double start, double end, double from, double to) {
            return from + (to - from) * easeIn((f - start) / (end - start));
        };
        if (f < 0.25) return segment(0, 0.25, 4, 20);
        if (f < 0.75) return segment(0.25, 0.75, 20, 2);
        return segment(0.75, 1, 2, 4);
    };
    std::vector<Sample> samples;
    for (double t = 0; t < 13; t += 0.29) samples.push_back({t, reference(t)});
    samples.push_back({3600.5, reference(3600.5)});
    const double worst = worstError(*ui, samples, [&] { return b.lift; });
    std::printf("lift through keyframes 4, 20 at 0.25, 2 at 0.75, 4 (ease-in): worst error %.3g px\n", worst);
    EXPECT_LT(worst, 8e-6);
    EXPECT_TRUE(isAnimating(UiInternals::tree(*ui))) << "an infinite animation runs on";
}

TEST(Animations, AnglesColoursAndLengthsMove) {
    // The image has no picture (a warning): its rotation is what is measured.
    UiLoadResult loaded = test::loadMarkup(R"(<ui><column>
  <image id="spinner" width="40" height="40">
    <animation property="rotation" from="0deg" to="360deg" duration="1.2s" easing="linear" repeat="infinite"/>
  </image>
  <button id="glow" emission="#000000">
    <animation property="emission" to="#ff8040" duration="1s" easing="linear"/>
    <animation property="width" from="100px" to="200px" duration="1s" easing="linear"/>
  </button>
</column></ui>)");
    ASSERT_TRUE(loaded.ui) << test::printed(loaded.diagnostics);
    Ui* ui = loaded.ui.get();
    Widget& spinner = test::widgetById(UiInternals::tree(*ui).root, "spinner");
    Widget& glow = test::widgetById(UiInternals::tree(*ui).root, "glow");
    ui->update(0.25);
    EXPECT_NEAR(glow.emission.r, 0.25f, 1e-6f);
    EXPECT_NEAR(glow.emission.g, 0.25f * 128.0f / 255.0f, 1e-6f);
    EXPECT_NEAR(glow.width.value, 125.0f, 1e-4f);
    ui->update(10.0);  // 10.25 s: 8 turns and a half, and then some
    const double expected = std::fmod(10.25, 1.2) / 1.2 * 2 * 3.14159265358979323846;
    std::printf("rotation at 10.25 s of 1.2 s turns: %.6f rad, expected %.6f\n", spinner.rotationRadians, expected);
    EXPECT_NEAR(spinner.rotationRadians, expected, 1e-5);
    EXPECT_EQ(glow.emission, glm::vec4(0, 0, 0, 1)) << "its one iteration over, the emission is its own again";
    EXPECT_EQ(glow.width, (Length{Length::Unit::Auto, 0.0f}));
}

TEST(Animations, BoundRunningStartsFromTheBeginningAndStoppingGivesTheOwnValueBack) {
    auto ui = loadClean(R"(<ui>
  <data><value name="player.playing" type="boolean"/></data>
  <button id="b" opacity="0.9">
    <animation property="opacity" from="0" to="1" duration="1s" easing="linear" repeat="infinite"
               running="{player.playing}"/>
  </button>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    ui->update(0.3);
    EXPECT_FLOAT_EQ(b.opacity, 0.9f) << "not running";
    EXPECT_FALSE(isAnimating(tree));
    ASSERT_TRUE(ui->setData("player.playing", true));
    EXPECT_FLOAT_EQ(b.opacity, 0.0f) << "it starts at its beginning";
    EXPECT_TRUE(isAnimating(tree));
    ui->update(0.4);
    EXPECT_NEAR(b.opacity, 0.4f, 1e-6f);
    ASSERT_TRUE(ui->setProperty("b", "opacity", "0.7"));  // the own value changes while it runs
    ui->update(0.2);
    EXPECT_NEAR(b.opacity, 0.6f, 1e-6f) << "the animation still shows over it";
    ASSERT_TRUE(ui->setData("player.playing", false));
    EXPECT_FLOAT_EQ(b.opacity, 0.7f) << "stopped, the property shows the own value it was last given";
    EXPECT_FALSE(isAnimating(tree));
    ASSERT_TRUE(ui->setData("player.playing", true));
    ui->update(0.25);
    EXPECT_NEAR(b.opacity, 0.25f, 1e-6f) << "started again, from its beginning";
}

TEST(Animations, AnAnimationShowsOverAStateAndItsTransition) {
    auto ui = loadClean(R"(<ui><button id="b" tint="#ffffff">
  <state name="hovered" opacity="0.5"/>
  <transition property="opacity" duration="1s" easing="linear"/>
  <animation property="tint" from="#000000" to="#ffffff" duration="1s" easing="linear" repeat="infinite"/>
</button></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    setInteractionState(tree, b, "hovered", true);
    ui->update(0.5);
    EXPECT_NEAR(b.opacity, 0.75f, 1e-6f) << "the transition runs beside the animation";
    ASSERT_TRUE(b.tint);
    EXPECT_GT(b.tint->r, 0.0f);
    EXPECT_LT(b.tint->r, 1.0f);
}

// An <animation> declared in a <state> runs while the state is on, as a CSS animation named under :hover or
// :checked does: from its beginning each time the state turns on, the own value back when it turns off.
TEST(Animations, AnAnimationInAStateRunsWhileTheStateIsOn) {
    auto ui = loadClean(R"(<ui><column>
  <toggle id="play" opacity="0.9">
    <state name="checked" tint="#ffd080">
      <animation property="opacity" from="0.2" to="1" duration="1s" easing="linear" repeat="infinite"/>
    </state>
  </toggle>
  <toggle id="on" checked="true" opacity="0.9">
    <state name="checked"><animation property="opacity" from="0" to="1" duration="2s" easing="linear"/></state>
  </toggle>
  <button id="b" text="Hover" lift="2">
    <state name="hovered"><animation property="lift" to="12" duration="1s" easing="linear"/></state>
  </button>
</column></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& play = test::widgetById(tree.root, "play");
    Widget& on = test::widgetById(tree.root, "on");
    Widget& b = test::widgetById(tree.root, "b");
    EXPECT_FLOAT_EQ(on.opacity, 0.0f) << "a state on when the UI loads runs its animation from the load";
    ui->update(0.5);
    EXPECT_FLOAT_EQ(play.opacity, 0.9f) << "unchecked: its animation does not run";
    EXPECT_NEAR(on.opacity, 0.25f, 1e-6f);
    ASSERT_TRUE(ui->click("play"));
    EXPECT_FLOAT_EQ(play.opacity, 0.2f) << "checked: it starts from its beginning";
    ui->update(0.25);
    EXPECT_NEAR(play.opacity, 0.4f, 1e-6f);
    ui->update(1.0);
    EXPECT_NEAR(play.opacity, 0.4f, 1e-6f) << "an infinite animation goes round while the state stays on";
    ASSERT_TRUE(ui->click("play"));
    EXPECT_FLOAT_EQ(play.opacity, 0.9f) << "unchecked: stopped, the own value back";
    ui->update(0.5);
    EXPECT_FLOAT_EQ(play.opacity, 0.9f);
    ASSERT_TRUE(ui->click("play"));
    ui->update(0.5);
    EXPECT_NEAR(play.opacity, 0.6f, 1e-6f) << "checked again: from its beginning again";

    ASSERT_TRUE(ui->hover("b"));
    ui->update(0.5);
    EXPECT_NEAR(b.lift, 7.0f, 1e-5f) << "hovered, the lift rises from its own 2 toward 12";
    ASSERT_TRUE(ui->hover("play"));
    EXPECT_FLOAT_EQ(b.lift, 2.0f) << "the pointer gone, the lift is its own again";
    ui->update(2.0);
    EXPECT_FLOAT_EQ(on.opacity, 0.9f) << "a finite animation ends and gives the own value back though the state stays on";
}

// A bound `running` inside a <repeat>'s template: each row's animation follows its own item ({item.playing}),
// or the data all rows share ({player.on}).
TEST(Animations, ABoundRunningInARowTemplateFollowsEachRowsOwnItem) {
    auto ui = loadClean(R"(<ui>
  <data>
    <value name="player.on" type="boolean"/>
    <list name="tracks">
      <field name="title" type="text"/>
      <field name="playing" type="boolean"/>
      <item title="So What" playing="false"/>
      <item title="Blue in Green" playing="true"/>
      <item title="All Blues" playing="false"/>
    </list>
  </data>
  <column id="rows">
    <repeat model="{tracks}">
      <button text="{item.title}" opacity="0.9" lift="3">
        <animation property="opacity" from="0" to="1" duration="1s" easing="linear" repeat="infinite"
                   running="{item.playing}"/>
        <animation property="lift" from="10" to="20" duration="1s" easing="linear" running="{player.on}"/>
      </button>
    </repeat>
  </column>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    const auto row = [&](std::size_t i) -> const Widget& { return *test::widgetById(tree.root, "rows").children.at(i); };
    ui->update(0.25);
    EXPECT_FLOAT_EQ(row(0).opacity, 0.9f);
    EXPECT_NEAR(row(1).opacity, 0.25f, 1e-6f) << "the playing row's animation runs";
    EXPECT_FLOAT_EQ(row(2).opacity, 0.9f);
    ListModel tracks = ui->list("tracks").value();
    ASSERT_TRUE(tracks.set(0, "playing", true));
    ASSERT_TRUE(tracks.set(1, "playing", false));
    ui->update(0.5);
    EXPECT_NEAR(row(0).opacity, 0.5f, 1e-6f) << "row 0 started when its item turned true";
    EXPECT_FLOAT_EQ(row(1).opacity, 0.9f) << "row 1 stopped when its item turned false";
    EXPECT_FLOAT_EQ(row(2).opacity, 0.9f);
    ASSERT_TRUE(tracks.insert(0, {{"title", std::string("Flamenco Sketches")}, {"playing", true}}));
    ui->update(0.25);
    EXPECT_NEAR(row(0).opacity, 0.25f, 1e-6f) << "an inserted row runs its own from when it was built";
    EXPECT_NEAR(row(1).opacity, 0.75f, 1e-6f);

    for (std::size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(row(i).lift, 3.0f);
    ASSERT_TRUE(ui->setData("player.on", true));
    ui->update(0.5);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(row(i).lift, 15.0f, 1e-5f) << "every row follows the data, row " << i;
    ASSERT_TRUE(ui->setData("player.on", false));
    for (std::size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(row(i).lift, 3.0f);
}

TEST(Animations, LintReportsEachMistakeAtItsColumn) {
    const UiLoadResult result = test::loadMarkup(R"(<ui>
  <data><value name="player.playing" type="boolean"/><list name="tracks"><field name="on" type="boolean"/></list></data>
  <column>
    <image id="i">
      <animation property="rotaton" to="1turn" duration="1s"/>
      <animation property="visible" to="false" duration="1s"/>
      <animation property="rotation" from="red" to="90deg" duration="1s"/>
      <animation property="opacity" to="0" duration="1s" repeat="0"/>
      <animation property="opacity" to="0" duration="1s" repeat="2.5" direction="backwards"/>
      <animation property="opacity" to="0" duration="1s" running="{player.playing + 1}"/>
      <animation property="opacity" to="0" duration="1s" running="{player.plying}"/>
      <animation property="opacity" duration="1s"/>
      <animation property="opacity" from="1" duration="1s"><keyframe at="0" value="0.5"/><label/></animation>
    </image>
    <button>
      <state name="hovered"><animation property="lift" to="4" duration="1s" running="true"/><label/></state>
    </button>
    <repeat model="{tracks}">
      <button><animation property="lift" to="4" duration="1s" running="{item.on &amp;&amp; player.playing}"/></button>
    </repeat>
  </column>
  <animation property="opacity" to="0" duration="1s"/>
  <style selector="button"><state name="pressed"><animation property="lift" to="4" duration="1s"/></state></style>
</ui>)");
    const std::string out = test::printed(result.diagnostics);
    EXPECT_NE(out.find("case.xml:5:28: error: invalid value 'rotaton' for 'property': expected a property of <image>; "
                       "did you mean 'rotation'?"), std::string::npos);
    EXPECT_NE(out.find("case.xml:6:28: error: 'visible' cannot be animated"), std::string::npos);
    EXPECT_NE(out.find("case.xml:7:44: error: invalid value 'red' for 'from': expected"), std::string::npos);
    EXPECT_NE(out.find("(the type of 'rotation')"), std::string::npos);
    EXPECT_NE(out.find("case.xml:8:66: error: invalid value '0' for 'repeat': expected a whole number of iterations"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:9:66: error: invalid value '2.5' for 'repeat'"), std::string::npos);
    EXPECT_NE(out.find("case.xml:9:82: error: invalid value 'backwards' for 'direction': expected one of normal, alternate"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:10:83: error: cannot apply '+' to a boolean and a number"), std::string::npos)
        << "a type error inside the value is at its operator";
    EXPECT_NE(out.find("case.xml:11:68: error: binding to undeclared data 'player.plying'; did you mean 'player.playing'?"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:12:7: error: <animation> has no values"), std::string::npos);
    EXPECT_NE(out.find("case.xml:13:74: error: <animation> has two values at 0"), std::string::npos);
    EXPECT_NE(out.find("case.xml:13:90: error: <animation> holds only <keyframe> elements, not <label>"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:16:77: error: an <animation> inside a <state> runs while the state is on: it takes "
                       "no 'running'"), std::string::npos);
    EXPECT_NE(out.find("case.xml:16:93: error: <state> holds only <animation> elements, not <label>"), std::string::npos);
    EXPECT_NE(out.find("case.xml:19:72: error: a value that reads the row (item.*) cannot read data too"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:22:3: error: <animation> belongs inside a widget"), std::string::npos);
    EXPECT_NE(out.find("case.xml:23:50: error: an <animation> runs in a widget's own <state>, not a style's"),
              std::string::npos);
}

}  // namespace
}  // namespace glint
