// Widget types registered from C++: what the builder refuses, and a registered element used by markup as any
// built-in widget is: attributes, diagnostics, styles, states, bindings, the by-name API, input and drawing.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>
#include <glint/WidgetType.h>

#include "markup_loading.h"
#include "pixel_stats.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace glint {
namespace {

// A gauge: a track of `segments` lit pads, the first value * segments of them glowing in `accent`.
WidgetType::Builder gaugeBuilder() {
    return WidgetType::Builder("gauge")
        .number("value", 0.5, 0.0, 1.0)
        .number("segments", 4, 1, 32)
        .color("accent", {1.0f, 0.5f, 0.0f, 1.0f})
        .text("caption", "")
        .interactive()
        .size(120, 40)
        .draw([](const WidgetInstance& gauge, WidgetCanvas& canvas) {
            const UiRect frame = gauge.frame();
            const int segments = static_cast<int>(gauge.number("segments"));
            const int lit = static_cast<int>(gauge.number("value") * segments + 0.5);
            const float width = frame.width / static_cast<float>(segments);
            for (int i = 0; i < segments; ++i) {
                SurfaceDraw pad;
                pad.rect = {frame.x + width * static_cast<float>(i) + 2.0f, frame.y, width - 4.0f, frame.height};
                pad.cornerRadius = 4.0f;
                pad.bevelWidth = 3.0f;
                if (i < lit) {
                    pad.material = "plastic";
                    pad.emission = gauge.linearColor("accent") * (gauge.hovered() ? 2.0f : 1.0f);
                }
                canvas.surface(pad);
            }
            if (const std::string caption = gauge.text("caption"); !caption.empty()) {
                canvas.text({frame, caption, 14.0f, {1, 1, 1, 1}, TextAlignment::Center});
            }
        });
}

WidgetRegistry gaugeRegistry() {
    WidgetRegistry registry;
    Result<WidgetType> gauge = gaugeBuilder().build();
    EXPECT_TRUE(gauge) << (gauge ? "" : gauge.error());
    if (gauge) {
        EXPECT_TRUE(registry.add(gauge.value()));
    }
    return registry;
}

std::unique_ptr<Ui> load(const std::string& markup, const WidgetRegistry& registry) {
    return test::loadClean(markup, "gauges.xml", registry);
}

std::string errorsOf(const std::string& markup, const WidgetRegistry& registry) {
    return test::loadErrors(markup, "gauges.xml", registry);
}

std::string buildError(WidgetType::Builder builder) {
    Result<WidgetType> built = builder.build();
    return built ? std::string("(built)") : built.error();
}

const WidgetType::DrawFunction kDrawNothing = [](const WidgetInstance&, WidgetCanvas&) {};

TEST(CustomWidgetType, BuilderRefusesWhatMarkupCouldNotUse) {
    EXPECT_NE(buildError(WidgetType::Builder("Gauge").draw(kDrawNothing)).find("lower case"), std::string::npos);
    EXPECT_NE(buildError(WidgetType::Builder("button").draw(kDrawNothing)).find("built-in element"), std::string::npos);
    // The markup's other elements (<state>, <repeat>) are not the widgets module's to know: such a type builds, and
    // the UI it enters refuses it by markup's element table, in the builder's words.
    Result<WidgetType> state = WidgetType::Builder("state").draw(kDrawNothing).build();
    ASSERT_TRUE(state) << state.error();
    WidgetRegistry withState;
    withState.add(std::move(state).value());
    EXPECT_NE(errorsOf("<ui/>", withState).find("widget type 'state': <state> is a built-in element"), std::string::npos)
        << errorsOf("<ui/>", withState);
    EXPECT_NE(buildError(WidgetType::Builder("gauge")).find("no draw function"), std::string::npos);
    EXPECT_NE(buildError(WidgetType::Builder("gauge").number("width", 1, 0, 2).draw(kDrawNothing))
                  .find("attribute every widget has"),
              std::string::npos);
    EXPECT_NE(buildError(WidgetType::Builder("gauge").number("v", 0, 0, 1).boolean("v", true).draw(kDrawNothing))
                  .find("declared twice"),
              std::string::npos);
    EXPECT_NE(buildError(WidgetType::Builder("gauge").number("v", 2, 0, 1).draw(kDrawNothing)).find("initial value"),
              std::string::npos);
    EXPECT_NE(buildError(WidgetType::Builder("gauge").size(0, 10).draw(kDrawNothing)).find("size"), std::string::npos);
    EXPECT_NE(buildError(WidgetType::Builder("knob").drag("level", DragAxis::Rotary).draw(kDrawNothing))
                  .find("drag of 'level', which is not a number property the type declares"),
              std::string::npos);
    EXPECT_NE(buildError(WidgetType::Builder("knob").text("level", "").drag("level", DragAxis::Rotary).draw(kDrawNothing))
                  .find("not a number property"),
              std::string::npos);
    // A type may reuse the name of a property that only some built-in kinds have.
    EXPECT_EQ(buildError(WidgetType::Builder("gauge").number("value", 0, 0, 1).text("text", "").draw(kDrawNothing)),
              "(built)");
}

TEST(CustomWidgetType, RegistryRefusesTheSameElementTwice) {
    WidgetRegistry registry = gaugeRegistry();
    const Result<bool> again = registry.add(gaugeBuilder().build().value());
    ASSERT_FALSE(again);
    EXPECT_NE(again.error().find("<gauge> is already registered"), std::string::npos) << again.error();
    EXPECT_NE(registry.find("gauge"), nullptr);
    EXPECT_EQ(registry.find("dial"), nullptr);
}

TEST(CustomWidgetMarkup, ElementTakesItsPropertiesAndTheCommonAttributes) {
    std::unique_ptr<Ui> ui = load(R"(<ui width="200" height="60">
  <gauge id="fuel" value="0.75" segments="8" accent="#00ff00" width="180" opacity="0.9" material="gold"/>
</ui>)",
                                  gaugeRegistry());
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->property("fuel", "value").value(), "0.75");
    EXPECT_EQ(ui->property("fuel", "segments").value(), "8");
    EXPECT_EQ(ui->property("fuel", "accent").value(), "#00ff00");
    EXPECT_EQ(ui->property("fuel", "caption").value(), "") << "an undeclared attribute keeps the type's initial value";
    EXPECT_EQ(ui->property("fuel", "material").value(), "gold");
    EXPECT_EQ(ui->property("fuel", "width").value(), "180");
}

TEST(CustomWidgetMarkup, MistakesAreDiagnosedAtTheirLineAndColumn) {
    const WidgetRegistry registry = gaugeRegistry();
    const std::string badValue = errorsOf("<ui>\n  <gauge value=\"2\"/>\n</ui>", registry);
    EXPECT_NE(badValue.find("gauges.xml:2:17: error: invalid value '2' for 'value': expected a number from 0 to 1"),
              std::string::npos)
        << badValue;
    const std::string misspelt = errorsOf("<ui>\n  <gauge segmnts=\"3\"/>\n</ui>", registry);
    EXPECT_NE(misspelt.find("gauges.xml:2:10: error: unknown attribute 'segmnts' on <gauge>; did you mean 'segments'?"),
              std::string::npos)
        << misspelt;
    const std::string unknown = errorsOf("<ui>\n  <gauje/>\n</ui>", registry);
    EXPECT_NE(unknown.find("unknown element <gauje>; did you mean <gauge>?"), std::string::npos) << unknown;
    const std::string unregistered = errorsOf("<ui>\n  <gauge/>\n</ui>", WidgetRegistry{});
    EXPECT_NE(unregistered.find("unknown element <gauge>"), std::string::npos) << unregistered;
    const std::string leaf = errorsOf("<ui>\n  <gauge><label/></gauge>\n</ui>", registry);
    EXPECT_NE(leaf.find("<gauge> cannot contain elements"), std::string::npos) << leaf;
}

TEST(CustomWidgetMarkup, StylesStatesAndBindingsReachDeclaredProperties) {
    const std::string wrongElement = errorsOf(R"(<ui><style selector="gauge" value="0.5"/><slider/></ui>)", WidgetRegistry{});
    EXPECT_NE(wrongElement.find("'gauge' is not a widget element"), std::string::npos) << wrongElement;
    std::unique_ptr<Ui> ui = load(R"(<ui width="200" height="60">
  <data><value name="car.fuel" type="number" default="0.25"/></data>
  <style selector="gauge" segments="10"/>
  <gauge id="fuel" value="{car.fuel}">
    <state name="hovered" accent="#ff0000"/>
  </gauge>
</ui>)",
             gaugeRegistry());
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->property("fuel", "segments").value(), "10") << "the element style set a declared property";
    EXPECT_EQ(ui->property("fuel", "value").value(), "0.25") << "the binding carried the initial value";
    ASSERT_TRUE(ui->setData("car.fuel", 0.5));
    EXPECT_EQ(ui->property("fuel", "value").value(), "0.5") << "the binding followed setData";

    ui->layout({200, 60});
    EXPECT_EQ(ui->property("fuel", "accent").value(), "#ff8000");
    ui->handlePointer({PointerEvent::Type::Move, 60.0f, 20.0f});
    EXPECT_EQ(ui->property("fuel", "accent").value(), "#ff0000") << "the hovered state overrode a declared colour";
    ui->handlePointer({PointerEvent::Type::Move, 199.0f, 59.0f});
    EXPECT_EQ(ui->property("fuel", "accent").value(), "#ff8000") << "leaving restored it";
}

TEST(CustomWidgetMarkup, ClassAndIdStylesReachDeclaredPropertiesAsBuiltInOnes) {
    std::unique_ptr<Ui> ui = load(R"(<ui width="400" height="60">
  <style selector=".big" segments="10" width="150"/>
  <style selector="#fuel" accent="#00ff00">
    <state name="hovered" accent="#ff0000"/>
    <transition property="accent" duration="100ms"/>
  </style>
  <row>
    <gauge id="fuel" class="big"/>
    <button id="go" class="big"/>
  </row>
</ui>)",
                                  gaugeRegistry());
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->property("fuel", "segments").value(), "10") << "a class style set a declared number";
    EXPECT_EQ(ui->property("fuel", "width").value(), "150");
    EXPECT_EQ(ui->property("go", "width").value(), "150") << "and a built-in property on both";
    EXPECT_EQ(ui->property("fuel", "accent").value(), "#00ff00") << "an id style set a declared colour";
    ui->layout({400, 60});
    ui->handlePointer({PointerEvent::Type::Move, 60.0f, 20.0f});
    ui->update(1.0);  // past the transition
    EXPECT_EQ(ui->property("fuel", "accent").value(), "#ff0000") << "the id style's state reached the declared colour";
}

TEST(CustomWidgetMarkup, AClassStyleValueThatSuitsOnlySomeClassesIsAWarningNamingTheType) {
    const std::string markup = R"(<ui>
  <style selector=".loud" value="5"/>
  <gauge id="meter" class="loud"/><slider id="knob" class="loud" maximum="10"/>
</ui>)";
    UiLoadResult loaded = Ui::loadString(markup, "gauges.xml", gaugeRegistry());
    ASSERT_TRUE(loaded.ui) << "a slider takes 5: not an error";
    ASSERT_EQ(loaded.diagnostics.size(), 1u);
    const std::string warning = formatDiagnostic(loaded.diagnostics[0]);
    EXPECT_NE(warning.find("gauges.xml:2:34: warning: '5' is not a value of <gauge>'s 'value' (expected a number from "
                           "0 to 1): this style leaves it alone on <gauge>"),
              std::string::npos)
        << warning;
    EXPECT_EQ(loaded.ui->property("meter", "value").value(), "0.5") << "the gauge keeps its initial value";
    EXPECT_EQ(loaded.ui->property("knob", "value").value(), "5");

    const std::string none = errorsOf(R"(<ui><style selector=".x" segments="many"/><gauge class="x"/></ui>)", gaugeRegistry());
    EXPECT_NE(none.find("invalid value 'many' for 'segments': expected a number from 1 to 32"), std::string::npos) << none;
    const std::string misspelt = errorsOf(R"(<ui><style selector=".x" segmnts="3"/><gauge class="x"/></ui>)", gaugeRegistry());
    EXPECT_NE(misspelt.find("did you mean 'segments'?"), std::string::npos) << misspelt;
}

TEST(CustomWidgetApi, SetPropertyByNameValidatesLikeMarkup) {
    std::unique_ptr<Ui> ui = load(R"(<ui><gauge id="fuel"/><button id="go"/></ui>)", gaugeRegistry());
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->setProperty("fuel", "segments", "12"));
    EXPECT_EQ(ui->property("fuel", "segments").value(), "12");
    const Result<bool> wrongType = ui->setProperty("fuel", "accent", "loud");
    ASSERT_FALSE(wrongType);
    EXPECT_NE(wrongType.error().find("expected a colour"), std::string::npos) << wrongType.error();
    const Result<bool> unknown = ui->setProperty("fuel", "needle", "1");
    ASSERT_FALSE(unknown);
    EXPECT_NE(unknown.error().find("<gauge id=\"fuel\"> has no property 'needle'"), std::string::npos) << unknown.error();
    EXPECT_FALSE(ui->property("go", "segments")) << "a declared property belongs to its type only";
}

TEST(CustomWidgetApi, InteractiveTypeIsHitTestedAndClicksCallItsHandler) {
    std::unique_ptr<Ui> ui = load(R"(<ui width="200" height="60"><gauge id="fuel" on-click="refuel"/></ui>)",
                                  gaugeRegistry());
    ASSERT_TRUE(ui);
    std::vector<UiEvent> heard;
    ui->registerHandler("refuel", [&](const UiEvent& event) { heard.push_back(event); });
    ui->layout({200, 60});
    EXPECT_EQ(ui->hitTest(60.0f, 20.0f), "fuel");
    ui->handlePointer({PointerEvent::Type::Press, 60.0f, 20.0f});
    ui->handlePointer({PointerEvent::Type::Release, 60.0f, 20.0f});
    ASSERT_EQ(heard.size(), 1u);
    EXPECT_EQ(heard[0].name, "click");
    EXPECT_EQ(heard[0].widgetId, "fuel");
    // Keyboard focus reaches it, and activation clicks as it does a button.
    ui->handleKey(NavigationKey::Tab);
    EXPECT_EQ(ui->focusedId(), "fuel");
    ui->handleKey(NavigationKey::Activate);
    EXPECT_EQ(heard.size(), 2u);

    WidgetRegistry passive;
    ASSERT_TRUE(passive.add(WidgetType::Builder("badge").draw(kDrawNothing).build().value()));
    std::unique_ptr<Ui> badge = load(R"(<ui width="200" height="200"><badge id="b"/></ui>)", passive);
    ASSERT_TRUE(badge);
    badge->layout({200, 200});
    EXPECT_EQ(badge->hitTest(50.0f, 50.0f), "") << "a type that is not interactive is not a control";
}

// Knobs and faders: a type whose declared number the user drags, as a slider's value.
WidgetRegistry dialRegistry() {
    WidgetRegistry registry;
    for (const auto& [element, axis] : {std::pair{"knob", DragAxis::Rotary}, std::pair{"fader", DragAxis::Vertical},
                                        std::pair{"crossfader", DragAxis::Horizontal}}) {
        Result<WidgetType> type =
            WidgetType::Builder(element).number("level", 0.0, -10.0, 10.0).drag("level", axis).draw(kDrawNothing).build();
        EXPECT_TRUE(type) << (type ? "" : type.error());
        if (type) {
            EXPECT_TRUE(registry.add(type.value()));
        }
    }
    return registry;
}

float level(const Ui& ui, const std::string& id) { return std::stof(ui.property(id, "level").value()); }

TEST(CustomWidgetApi, ADraggedNumberFollowsThePointerAlongItsAxis) {
    std::unique_ptr<Ui> ui = load(R"(<ui width="300" height="100">
  <data><value name="mixer.gain" type="number" default="0"/></data>
  <row>
    <knob id="gain" width="100" height="100" level="{mixer.gain}" on-change="changed"/>
    <fader id="fader" width="100" height="100"/>
    <crossfader id="cross" width="100" height="100"/>
  </row>
</ui>)",
                                  dialRegistry());
    ASSERT_TRUE(ui);
    int changes = 0;
    ui->registerHandler("changed", [&](const UiEvent& event) {
        EXPECT_EQ(event.name, "change");
        EXPECT_EQ(event.widgetId, "gain");
        ++changes;
    });
    ui->layout({300, 100});
    // The knob's centre is (50, 50); its 270 degrees run from lower left (-10) through the top (0) to lower right.
    ui->handlePointer({PointerEvent::Type::Press, 50.0f, 10.0f});
    EXPECT_NEAR(level(*ui, "gain"), 0.0f, 1e-4f) << "straight up is the middle of the range";
    ui->handlePointer({PointerEvent::Type::Move, 90.0f, 50.0f});
    EXPECT_NEAR(level(*ui, "gain"), 10.0f * 90.0f / 135.0f, 1e-3f) << "a quarter turn clockwise";
    ui->handlePointer({PointerEvent::Type::Move, 55.0f, 95.0f});
    EXPECT_NEAR(level(*ui, "gain"), 10.0f, 1e-4f) << "below the centre, the nearer end";
    ui->handlePointer({PointerEvent::Type::Move, 250.0f, 50.0f});
    EXPECT_NEAR(level(*ui, "gain"), 10.0f * 90.0f / 135.0f, 1e-3f) << "the drag follows the pointer off the widget";
    ui->handlePointer({PointerEvent::Type::Release, 250.0f, 50.0f});
    EXPECT_NEAR(std::get<double>(ui->data("mixer.gain").value()), 10.0 * 90.0 / 135.0, 1e-3) << "two-way binding";
    EXPECT_EQ(changes, 3) << "one change per move that changed it (the press left it at 0)";
    ui->handlePointer({PointerEvent::Type::Move, 50.0f, 10.0f});
    EXPECT_NEAR(level(*ui, "gain"), 10.0f * 90.0f / 135.0f, 1e-3f) << "released, the pointer no longer drags";

    // A fader runs from the bottom (-10) to the top; a crossfader from left to right.
    ui->handlePointer({PointerEvent::Type::Press, 150.0f, 75.0f});
    EXPECT_NEAR(level(*ui, "fader"), -5.0f, 1e-4f);
    ui->handlePointer({PointerEvent::Type::Move, 150.0f, -40.0f});
    EXPECT_NEAR(level(*ui, "fader"), 10.0f, 1e-4f) << "held within its declared range";
    ui->handlePointer({PointerEvent::Type::Release, 150.0f, -40.0f});
    ui->handlePointer({PointerEvent::Type::Press, 210.0f, 50.0f});
    EXPECT_NEAR(level(*ui, "cross"), -8.0f, 1e-4f);
    ui->handlePointer({PointerEvent::Type::Release, 210.0f, 50.0f});
}

TEST(CustomWidgetApi, ADraggedNumberStepsWithTheKeysAndStaysInItsRange) {
    std::unique_ptr<Ui> ui = load(R"(<ui width="100" height="100"><knob id="gain" level="9"/></ui>)", dialRegistry());
    ASSERT_TRUE(ui);
    ui->layout({100, 100});
    ui->handleKey(NavigationKey::Tab);
    ASSERT_EQ(ui->focusedId(), "gain") << "a type with a drag is a control";
    EXPECT_TRUE(ui->handleKey(NavigationKey::Increase));
    EXPECT_NEAR(level(*ui, "gain"), 10.0f, 1e-4f) << "a twentieth of 20 is 1";
    ui->handleKey(NavigationKey::Increase);
    EXPECT_NEAR(level(*ui, "gain"), 10.0f, 1e-4f) << "not past the maximum";
    ui->handleKey(NavigationKey::Decrease);
    ui->handleKey(NavigationKey::Decrease);
    EXPECT_NEAR(level(*ui, "gain"), 8.0f, 1e-4f);
}

TEST(CustomWidgetApi, ReloadKeepsTheRegisteredTypes) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "glint-custom-reload.xml";
    std::ofstream(file) << R"(<ui><gauge id="fuel" value="0.1"/></ui>)";
    UiLoadResult loaded = Ui::loadFile(file.string(), gaugeRegistry());
    ASSERT_TRUE(loaded.ui);
    std::ofstream(file) << R"(<ui><gauge id="fuel" value="0.9"/></ui>)";
    const std::vector<Diagnostic> diagnostics = loaded.ui->reload();
    for (const Diagnostic& d : diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    EXPECT_EQ(loaded.ui->property("fuel", "value").value(), "0.9");
    std::filesystem::remove(file);
}

TEST(CustomWidgetRender, DrawFunctionLightsWhatItDrawsWithTheSharedEnvironment) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({200, 60});
    ASSERT_TRUE(backend) << backend.error();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    ASSERT_TRUE(renderer) << renderer.error();
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(64).build();
    ASSERT_TRUE(lighting) << lighting.error();
    const auto frameOf = [&](const std::string& value) {
        std::unique_ptr<Ui> ui = load(R"(<ui width="200" height="60" background="#000000" bloom="0">
  <gauge id="fuel" width="200" height="60" segments="4" accent="#ff0000" value=")" + value + R"("/>
</ui>)",
                                      gaugeRegistry());
        EXPECT_TRUE(ui);
        EXPECT_TRUE(renderer.value()->render(*ui, *lighting.value()));
        return renderer.value()->readPixels();
    };
    const Rgba8Image empty = frameOf("0");
    const Rgba8Image half = frameOf("0.5");
    // Each pad is 46 px wide at x = 50 i + 2: the first two glow red at value 0.5, none at 0.
    const test::RegionStats padLit = test::regionStats(half, 10, 10, 40, 50);
    const test::RegionStats padDark = test::regionStats(empty, 10, 10, 40, 50);
    const test::RegionStats gap = test::regionStats(half, 0, 10, 1, 50);
    const test::RegionStats unlitPad = test::regionStats(half, 160, 10, 190, 50);
    std::printf("lit pad RGB %.0f %.0f %.0f, same pad unlit %.0f %.0f %.0f, gap luma %.1f, last pad luma %.1f (sd %.1f)\n",
                padLit.meanRed, padLit.meanGreen, padLit.meanBlue, padDark.meanRed, padDark.meanGreen,
                padDark.meanBlue, gap.meanLuma, unlitPad.meanLuma, unlitPad.lumaStdDev);
    EXPECT_GT(padLit.meanRed, padLit.meanGreen + 40.0) << "the glowing pad is not red";
    EXPECT_GT(padLit.meanRed, padDark.meanRed + 60.0) << "value 0.5 did not light the first pad";
    EXPECT_LT(gap.meanLuma, 5.0) << "the background between pads is not black";
    EXPECT_GT(unlitPad.meanLuma, 20.0) << "the unlit pad (chrome) did not reflect the studio";
    EXPECT_GT(unlitPad.lumaStdDev, 3.0) << "the chrome pad is flat: no environment in it";
}

// A type that holds children: its plate first, then a gold button on it, each lit by the shared environment.
TEST(CustomWidgetRender, ChildrenAreDrawnOverTheirWidgetsSurface) {
    WidgetRegistry registry;
    ASSERT_TRUE(registry.add(WidgetType::Builder("card")
                                 .children()
                                 .draw([](const WidgetInstance& card, WidgetCanvas& canvas) {
                                     SurfaceDraw plate;
                                     plate.rect = card.frame();
                                     plate.material = "ceramic";
                                     canvas.surface(plate);
                                 })
                                 .build()
                                 .value()));
    std::unique_ptr<Ui> ui = load(R"(<ui width="200" height="100" background="#000000" bloom="0">
  <card width="200" height="100" align="center"><button material="gold" width="80" height="40"/></card>
</ui>)",
                                  registry);
    ASSERT_TRUE(ui);
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({200, 100});
    ASSERT_TRUE(backend) << backend.error();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    ASSERT_TRUE(renderer) << renderer.error();
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(64).build();
    ASSERT_TRUE(lighting) << lighting.error();
    ASSERT_TRUE(renderer.value()->render(*ui, *lighting.value()));
    const Rgba8Image frame = renderer.value()->readPixels();
    const test::RegionStats plate = test::regionStats(frame, 20, 20, 50, 80);    // beside the button
    const test::RegionStats button = test::regionStats(frame, 75, 40, 125, 60);  // its face
    std::printf("ceramic plate RGB %.0f %.0f %.0f, gold button on it RGB %.0f %.0f %.0f\n", plate.meanRed,
                plate.meanGreen, plate.meanBlue, button.meanRed, button.meanGreen, button.meanBlue);
    EXPECT_GT(plate.meanLuma, 60.0) << "the card's plate is not drawn";
    EXPECT_LT(std::abs(plate.meanRed - plate.meanBlue), 25.0) << "the plate is ceramic, near white";
    EXPECT_GT(button.meanRed, button.meanBlue + 30.0) << "the gold button is not drawn over the plate";
}

}  // namespace
}  // namespace glint
