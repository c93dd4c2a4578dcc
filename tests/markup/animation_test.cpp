// <animation>: the value a property shows at stated times against a closed-form reference written here (the
// easing curve found by bisection on the cubic Bezier), for easing, alternate, repeat counts, a delay, keyframes
// and each kind of animatable value; what starts and stops it; and the mistakes glint lint reports.
#include "markup_test_support.h"

#include "widgets/transitions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

using test::loadClean;

// y where the Bezier's x is t, by 200 bisection steps on the curve parameter: slow and independent of
// easedProgress's Newton iteration.
double referenceEase(double x1, double y1, double x2, double y2, double t) {
    const auto bezier = [](double s, double p1, double p2) {
        return 3 * (1 - s) * (1 - s) * s * p1 + 3 * (1 - s) * s * s * p2 + s * s * s;
    };
    double low = 0, high = 1;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (low + high);
        (bezier(mid, x1, x2) < t ? low : high) = mid;
    }
    return bezier(0.5 * (low + high), y1, y2);
}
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

TEST(Animations, LintReportsEachMistakeAtItsColumn) {
    const UiLoadResult result = test::loadMarkup(R"(<ui>
  <data><value name="player.playing" type="boolean"/></data>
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
  </column>
  <animation property="opacity" to="0" duration="1s"/>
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
    EXPECT_NE(out.find("case.xml:16:3: error: <animation> belongs inside a widget"), std::string::npos);
}

}  // namespace
}  // namespace glint
