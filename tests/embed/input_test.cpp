// Widget geometry and input helpers as tests and automation use them: frameOf, hover, press, click and drag, and
// input that arrives before the first layout.
#include <glint/Ui.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace glint {
namespace {

constexpr const char* kMarkup = R"(<ui width="200" height="100">
  <data>
    <value name="player.volume" type="number" default="0.25"/>
  </data>
  <column width="100%" padding="10" spacing="10" align="center">
    <row spacing="10">
      <button id="play" width="80" height="40" on-click="play"/>
      <slider id="volume" width="80" height="20" value="{player.volume}"/>
    </row>
    <row spacing="10">
      <button id="stop" width="20" height="20" enabled="false" on-click="stop"/>
      <label id="title" text="Night Drive" width="60" height="20"/>
    </row>
  </column>
</ui>)";

std::unique_ptr<Ui> loadMarkup() {
    UiLoadResult loaded = Ui::loadString(kMarkup, "input.xml");
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    return std::move(loaded.ui);
}

TEST(EmbedGeometry, FrameOfIsWhereHitTestFindsTheWidget) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    ui->layout({200, 100});
    for (const std::string id : {"play", "volume"}) {
        const Result<UiRect> frame = ui->frameOf(id);
        ASSERT_TRUE(frame) << frame.error();
        const UiRect r = frame.value();
        EXPECT_EQ(r.width, 80.0f) << id;
        const float centreX = r.x + 0.5f * r.width, centreY = r.y + 0.5f * r.height;
        EXPECT_EQ(ui->hitTest(centreX, centreY), id);
        // The first and last pixels inside each edge are the widget's; half a pixel beyond them is padding or
        // spacing.
        EXPECT_EQ(ui->hitTest(r.x + 0.5f, centreY), id);
        EXPECT_EQ(ui->hitTest(r.x + r.width - 0.5f, centreY), id);
        EXPECT_EQ(ui->hitTest(centreX, r.y + 0.5f), id);
        EXPECT_EQ(ui->hitTest(centreX, r.y + r.height - 0.5f), id);
        EXPECT_EQ(ui->hitTest(r.x - 0.5f, centreY), "") << id;
        EXPECT_EQ(ui->hitTest(r.x + r.width + 0.5f, centreY), "") << id;
        EXPECT_EQ(ui->hitTest(centreX, r.y - 0.5f), "") << id;
        EXPECT_EQ(ui->hitTest(centreX, r.y + r.height + 0.5f), "") << id;
    }
}

TEST(EmbedGeometry, FrameOfFollowsTheLastLayout) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    ui->layout({200, 100});
    const UiRect small = ui->frameOf("title").value();
    ui->layout({400, 300});
    const UiRect large = ui->frameOf("title").value();
    // The rows are centred in the column: a wider framebuffer moves the label, keeping its size.
    EXPECT_NE(small.x, large.x);
    EXPECT_EQ(small.width, large.width);
    EXPECT_EQ(ui->hitTest(large.x + 0.5f * large.width, large.y + 0.5f * large.height), "")
        << "a label takes no input, so hitTest passes through it";
}

TEST(EmbedGeometry, UnknownIdIsAnErrorWithTheNearestId) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    const Result<UiRect> misspelt = ui->frameOf("plya");
    ASSERT_FALSE(misspelt);
    EXPECT_EQ(misspelt.error(), "no widget with id 'plya'; did you mean 'play'?");
    const Result<UiRect> unknown = ui->frameOf("rewind");
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error(), "no widget with id 'rewind'");
    const Result<UiRect> empty = ui->frameOf("");
    ASSERT_FALSE(empty);
    EXPECT_EQ(empty.error(), "no widget with id ''");
    const Result<bool> click = ui->click("volumes");
    ASSERT_FALSE(click);
    EXPECT_EQ(click.error(), "no widget with id 'volumes'; did you mean 'volume'?");
}

TEST(EmbedInput, ClickReachesTheHandler) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    std::vector<UiEvent> events;
    ui->registerHandler("play", [&](const UiEvent& event) { events.push_back(event); });
    ui->layout({200, 100});
    const Result<bool> clicked = ui->click("play");
    ASSERT_TRUE(clicked) << clicked.error();
    EXPECT_TRUE(clicked.value());
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].name, "click");
    EXPECT_EQ(events[0].widgetId, "play");
    EXPECT_EQ(ui->focusedId(), "play");
}

TEST(EmbedInput, PressHoldsTheWidgetDownUntilARelease) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    int clicks = 0;
    ui->registerHandler("play", [&](const UiEvent&) { ++clicks; });
    ASSERT_TRUE(ui->hover("play"));
    ASSERT_TRUE(ui->press("play"));
    EXPECT_EQ(clicks, 0) << "a press alone is no click";
    const UiRect play = ui->frameOf("play").value();
    ui->handlePointer({PointerEvent::Type::Release, play.x + 1.0f, play.y + 1.0f});
    EXPECT_EQ(clicks, 1);
}

TEST(EmbedInput, DragSetsTheSliderAndItsBoundValue) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    ui->layout({200, 100});
    const Result<bool> right = ui->drag("volume", {0.5f, 0.5f}, {1.2f, 0.5f});
    ASSERT_TRUE(right) << right.error();
    EXPECT_TRUE(right.value());
    EXPECT_EQ(std::get<double>(ui->data("player.volume").value()), 1.0) << "a drag past the right end sets the maximum";
    ASSERT_TRUE(ui->drag("volume", {0.9f, 0.5f}, {0.0f, 0.5f}));
    EXPECT_EQ(std::get<double>(ui->data("player.volume").value()), 0.0);
    // The knob's centre runs along the track inset by half a knob (the slider's height): the middle of the frame
    // is the middle of the range.
    ASSERT_TRUE(ui->drag("volume", {0.1f, 0.5f}, {0.5f, 0.5f}));
    EXPECT_NEAR(std::get<double>(ui->data("player.volume").value()), 0.5, 1e-6);
}

TEST(EmbedInput, InputThatWouldMissTheWidgetIsAnErrorAndSendsNothing) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    int stops = 0;
    ui->registerHandler("stop", [&](const UiEvent&) { ++stops; });
    ui->layout({200, 100});
    const Result<bool> disabled = ui->click("stop");
    ASSERT_FALSE(disabled);
    // The column centres its second row, 90 pixels wide, in the 180 inside its padding: the button's frame is
    // (55, 60, 20, 20).
    EXPECT_EQ(disabled.error(),
              "a pointer at (65, 70) in widget 'stop' reaches no widget: 'stop' is hidden, disabled or takes no input");
    const Result<bool> label = ui->hover("title");
    ASSERT_FALSE(label);
    EXPECT_NE(label.error().find("reaches no widget: 'title' is hidden, disabled or takes no input"), std::string::npos)
        << label.error();
    // Dragging from beyond the slider's left end would start on the button beside it.
    const Result<bool> outside = ui->drag("volume", {-0.2f, 0.5f}, {1.0f, 0.5f});
    ASSERT_FALSE(outside);
    EXPECT_NE(outside.error().find("in widget 'volume' reaches "), std::string::npos) << outside.error();
    EXPECT_EQ(stops, 0);
    EXPECT_EQ(std::get<double>(ui->data("player.volume").value()), 0.25) << "a failed drag moved the slider";
    EXPECT_EQ(ui->focusedId(), "") << "a failed input moved the focus";
}

TEST(EmbedInput, ACoveredWidgetNamesWhatIsOverIt) {
    UiLoadResult loaded = Ui::loadString(R"(<ui width="100" height="100">
  <button id="under" width="60" height="60"/>
  <button width="40" height="40"/>
</ui>)", "covered.xml");
    ASSERT_TRUE(loaded.ui);
    const Result<bool> covered = loaded.ui->click("under");
    ASSERT_FALSE(covered);
    EXPECT_EQ(covered.error(), "a pointer at (30, 30) in widget 'under' reaches <button> instead");
}

// Input sent before anything laid the UI out lands where a frame at the declared size would put the widgets.
TEST(EmbedInput, InputBeforeTheFirstLayoutUsesTheDeclaredSize) {
    std::unique_ptr<Ui> reference = loadMarkup();
    ASSERT_TRUE(reference);
    reference->layout(reference->declaredSize());
    const UiRect play = reference->frameOf("play").value();

    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    int clicks = 0;
    ui->registerHandler("play", [&](const UiEvent&) { ++clicks; });
    EXPECT_EQ(ui->hitTest(play.x + 0.5f * play.width, play.y + 0.5f * play.height), "play");
    std::unique_ptr<Ui> fresh = loadMarkup();
    ASSERT_TRUE(fresh);
    fresh->registerHandler("play", [&](const UiEvent&) { ++clicks; });
    const float x = play.x + 0.5f * play.width, y = play.y + 0.5f * play.height;
    EXPECT_TRUE(fresh->handlePointer({PointerEvent::Type::Press, x, y}));
    EXPECT_TRUE(fresh->handlePointer({PointerEvent::Type::Release, x, y}));
    EXPECT_EQ(clicks, 1);
}

}  // namespace
}  // namespace glint
