// Pointer and keyboard input on a loaded UI: hit testing, clicks, toggles, slider drags into a two-way binding,
// keyboard focus, and pressed-state overrides.
#include <glint/Ui.h>

#include "widgets/draw_list.h"
#include "widgets/widget_states.h"
#include "markup/ui_internals.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace glint {
namespace {

constexpr const char* kMarkup = R"(<ui width="400" height="100">
  <data><value name="player.volume" type="number" default="0.25"/></data>
  <row padding="10" spacing="10">
    <button id="play" width="100" height="40" on-click="play">
      <state name="pressed" opacity="0.5"/>
    </button>
    <toggle id="shuffle" width="60" height="30"/>
    <slider id="volume" width="200" height="20" value="{player.volume}"/>
  </row>
</ui>)";

class Input : public ::testing::Test {
protected:
    void SetUp() override {
        UiLoadResult loaded = Ui::loadString(kMarkup, "input.xml");
        for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
        ASSERT_TRUE(loaded.ui);
        ui = std::move(loaded.ui);
        ui->layout({400, 100});
        UiInternals::tree(*ui).behaviour.handlers->registerHandler("play", [this](const Event&) { ++clicks; });
    }
    Widget& widget(const std::string& id) {
        Widget* found = nullptr;
        auto visit = [&](auto&& self, Widget& w) -> void {
            if (w.id == id) found = &w;
            for (auto& child : w.children) self(self, *child);
        };
        visit(visit, UiInternals::tree(*ui).root);
        return *found;
    }
    void press(float x, float y) { ui->handlePointer({PointerEvent::Type::Press, x, y}); }
    void release(float x, float y) { ui->handlePointer({PointerEvent::Type::Release, x, y}); }
    std::unique_ptr<Ui> ui;
    int clicks = 0;
};

TEST_F(Input, HitTestFindsTheTopmostControl) {
    EXPECT_EQ(ui->hitTest(50, 30), "play");
    EXPECT_EQ(ui->hitTest(150, 25), "shuffle");
    EXPECT_EQ(ui->hitTest(300, 20), "volume");
    EXPECT_EQ(ui->hitTest(5, 5), "");
}

TEST_F(Input, PressAndReleaseOnAButtonClicksOncePressedStateShowsMeanwhile) {
    press(50, 30);
    EXPECT_FLOAT_EQ(widget("play").opacity, 0.5f) << "the pressed state's override is not applied";
    release(50, 30);
    EXPECT_EQ(clicks, 1);
    EXPECT_FLOAT_EQ(widget("play").opacity, 1.0f);
    press(50, 30);
    release(350, 90);  // released elsewhere: no click
    EXPECT_EQ(clicks, 1);
}

TEST_F(Input, ClickingAToggleFlipsIt) {
    press(150, 25);
    release(150, 25);
    EXPECT_TRUE(widget("shuffle").checked);
    press(150, 25);
    release(150, 25);
    EXPECT_FALSE(widget("shuffle").checked);
}

TEST_F(Input, DraggingTheSliderWritesTheBoundModelValue) {
    Widget& slider = widget("volume");
    EXPECT_FLOAT_EQ(slider.value, 0.25f);
    const float trackStart = slider.frame.x + 0.5f * slider.frame.height;
    const float trackLength = slider.frame.width - slider.frame.height;
    press(trackStart + 0.5f * trackLength, slider.frame.y + 5);
    ui->handlePointer({PointerEvent::Type::Move, trackStart + 0.8f * trackLength, slider.frame.y + 5});
    release(trackStart + 0.8f * trackLength, slider.frame.y + 5);
    EXPECT_NEAR(slider.value, 0.8f, 1e-4f);
    const DataValue* model = UiInternals::tree(*ui).behaviour.model->find("player.volume");
    ASSERT_NE(model, nullptr);
    EXPECT_NEAR(std::get<double>(*model), 0.8, 1e-4);
}

// The focus ring shows for keyboard focus only (CSS's :focus-visible); a pointer press focuses without one.
TEST_F(Input, OnlyTheKeyboardsFocusShowsTheRing) {
    const auto rings = [this] {
        std::vector<DrawCommand> commands;
        collectDrawList(UiInternals::tree(*ui), commands);
        return std::count_if(commands.begin(), commands.end(),
                             [](const DrawCommand& c) { return std::holds_alternative<FocusRing>(c); });
    };
    press(50, 30);
    release(50, 30);
    EXPECT_EQ(ui->focusedId(), "play") << "a press focuses what it presses";
    EXPECT_TRUE(isInteractionStateOn(UiInternals::tree(*ui), widget("play"), InteractionState::Focused));
    EXPECT_EQ(rings(), 0) << "a pointer's focus shows no ring";
    EXPECT_TRUE(ui->handleKey(NavigationKey::Activate)) << "a key on the focused widget acts and shows its ring";
    EXPECT_EQ(rings(), 1);
    EXPECT_EQ(clicks, 2);
    press(150, 25);
    EXPECT_EQ(ui->focusedId(), "shuffle");
    EXPECT_EQ(rings(), 0) << "the next press hides it again";
    EXPECT_TRUE(ui->handleKey(NavigationKey::Tab));
    EXPECT_EQ(ui->focusedId(), "volume") << "Tab goes on from the pressed control";
    EXPECT_EQ(rings(), 1);
}

TEST_F(Input, TabMovesFocusAndActivateUsesIt) {
    EXPECT_TRUE(ui->handleKey(NavigationKey::Tab));
    EXPECT_EQ(ui->focusedId(), "play");
    ui->handleKey(NavigationKey::Activate);
    EXPECT_EQ(clicks, 1);
    ui->handleKey(NavigationKey::Tab);
    ui->handleKey(NavigationKey::Tab);
    EXPECT_EQ(ui->focusedId(), "volume");
    ui->handleKey(NavigationKey::Increase);
    EXPECT_NEAR(widget("volume").value, 0.30f, 1e-5f);
    ui->handleKey(NavigationKey::ShiftTab);
    EXPECT_EQ(ui->focusedId(), "shuffle");
    ui->handleKey(NavigationKey::Activate);
    EXPECT_TRUE(widget("shuffle").checked);
}

}  // namespace
}  // namespace glint
