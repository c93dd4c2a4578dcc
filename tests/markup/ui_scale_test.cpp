// <ui scale>: where the layout puts UI units in the framebuffer, the draw list carried into framebuffer pixels, and
// pointer input carried back through the same transform.
#include <glint/Ui.h>

#include "markup/ui_internals.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace glint {
namespace {

constexpr const char* kPanel = R"(<ui width="200" height="100" scale="%s">
  <row padding="10" spacing="8">
    <button id="go" text="Go" width="80" height="40" on-click="go"/>
    <label id="caption" text="Scale" font-size="18"/>
  </row>
</ui>)";

std::unique_ptr<Ui> load(const std::string& policy) {
    char markup[512];
    std::snprintf(markup, sizeof markup, kPanel, policy.c_str());
    UiLoadResult loaded = Ui::loadString(markup, "scale.xml");
    EXPECT_TRUE(loaded.ui) << (loaded.diagnostics.empty() ? "" : formatDiagnostic(loaded.diagnostics[0]));
    return std::move(loaded.ui);
}

FrameDescription frameOf(Ui& ui, PixelSize size, float devicePixelRatio) {
    FrameDescription frame;
    UiInternals::prepareFrame(ui, size, devicePixelRatio, frame);
    return frame;
}

// The rectangle every command is placed by, and the length each carries beside it (a font size, a corner radius).
struct Placed {
    Rect rect;
    float length = 0.0f;
};
Placed placed(const DrawCommand& command) {
    return std::visit(
        [](const auto& c) -> Placed {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, TextRun>) return {c.box, c.fontSize};
            else if constexpr (std::is_same_v<T, LitSurface>) return {c.rect, c.shape.cornerRadius};
            else if constexpr (std::is_same_v<T, GlassGroupDraw>) return {glassGroupBounds(c), c.spacing};
            else return {c.rect, 0.0f};
        },
        command);
}

TEST(UiScale, TheDrawListAtTwiceTheDevicePixelRatioIsTheOneXListScaled) {
    std::unique_ptr<Ui> ui = load("device");
    ASSERT_TRUE(ui);
    const FrameDescription one = frameOf(*ui, {200, 100}, 1.0f);
    const UiRect laidOutAtOne = ui->frameOf("go").value();
    const FrameDescription two = frameOf(*ui, {400, 200}, 2.0f);
    EXPECT_EQ(ui->frameOf("go").value(), laidOutAtOne) << "the layout is in UI units: the same at 2x";
    EXPECT_EQ(ui->transform(), (UiTransform{2.0f, 0.0f, 0.0f}));
    EXPECT_EQ(two.settings.scale, 2.0f);
    ASSERT_EQ(one.commands.size(), two.commands.size());
    ASSERT_GE(one.commands.size(), 3u);
    for (std::size_t i = 0; i < one.commands.size(); ++i) {
        const Placed a = placed(one.commands[i]), b = placed(two.commands[i]);
        EXPECT_EQ(b.rect, (Rect{2 * a.rect.x, 2 * a.rect.y, 2 * a.rect.width, 2 * a.rect.height})) << "command " << i;
        EXPECT_EQ(b.length, 2 * a.length) << "command " << i;
    }
}

TEST(UiScale, FitKeepsTheDeclaredAspectAndCentresIt) {
    std::unique_ptr<Ui> ui = load("fit");
    ASSERT_TRUE(ui);
    const FrameDescription one = frameOf(*ui, {200, 100}, 1.0f);
    // 500x400 fits 200x100 at 2.5 (500 / 200), leaving 400 - 250 = 150 rows, half above and half below.
    const FrameDescription fitted = frameOf(*ui, {500, 400}, 1.0f);
    EXPECT_EQ(ui->transform(), (UiTransform{2.5f, 0.0f, 75.0f}));
    ASSERT_EQ(one.commands.size(), fitted.commands.size());
    for (std::size_t i = 0; i < one.commands.size(); ++i) {
        const Rect a = placed(one.commands[i]).rect, b = placed(fitted.commands[i]).rect;
        EXPECT_FLOAT_EQ(b.x, 2.5f * a.x) << "command " << i;
        EXPECT_FLOAT_EQ(b.y, 2.5f * a.y + 75.0f) << "command " << i;
        EXPECT_FLOAT_EQ(b.width / b.height, a.width / a.height) << "command " << i;
    }
    // A tall window: 300x600 fits at 1.5, centred across.
    frameOf(*ui, {300, 600}, 2.0f);
    EXPECT_EQ(ui->transform(), (UiTransform{1.5f, 0.0f, 225.0f})) << "fit takes no account of the device's ratio";
    frameOf(*ui, {600, 100}, 1.0f);
    EXPECT_EQ(ui->transform(), (UiTransform{1.0f, 200.0f, 0.0f}));
}

TEST(UiScale, DeviceAndNoneReflowTheLayout) {
    std::unique_ptr<Ui> device = load("device");
    ASSERT_TRUE(device);
    device->layout({600, 300}, 2.0f);
    EXPECT_EQ(device->transform(), (UiTransform{2.0f, 0.0f, 0.0f}));
    std::unique_ptr<Ui> none = load("none");
    ASSERT_TRUE(none);
    none->layout({600, 300}, 2.0f);
    EXPECT_EQ(none->transform(), UiTransform{}) << "none keeps a UI unit a framebuffer pixel";
    // The button stays 80x40 UI units in both; the row reflows across 300 and 600 units alike.
    EXPECT_EQ(device->frameOf("go").value(), none->frameOf("go").value());
}

TEST(UiScale, PointerInputAt2xAndInAFittedFrameReachesTheWidgetDrawnThere) {
    for (const auto& [policy, size, ratio] :
         {std::tuple{"device", PixelSize{400, 200}, 2.0f}, std::tuple{"fit", PixelSize{500, 400}, 1.0f}}) {
        SCOPED_TRACE(policy);
        std::unique_ptr<Ui> ui = load(policy);
        ASSERT_TRUE(ui);
        int clicks = 0;
        ui->registerHandler("go", [&clicks](const UiEvent&) { ++clicks; });
        ui->layout(size, ratio);
        const UiRect go = ui->frameOf("go").value();
        const UiTransform t = ui->transform();
        // The button's centre in framebuffer pixels, and a point past its right edge at 1x that is inside it at 2x.
        const float x = (go.x + 0.5f * go.width) * t.scale + t.offsetX, y = (go.y + 0.5f * go.height) * t.scale + t.offsetY;
        EXPECT_EQ(ui->hitTest(x, y), "go");
        EXPECT_EQ(ui->hitTest(go.x + go.width + 2.0f, y), "go") << "a 1x point past the button is in it here";
        EXPECT_EQ(ui->hitTest((go.x + go.width + 2.0f) * t.scale + t.offsetX, y), "");
        ui->handlePointer({PointerEvent::Type::Move, x, y});
        ui->handlePointer({PointerEvent::Type::Press, x, y});
        ui->handlePointer({PointerEvent::Type::Release, x, y});
        EXPECT_EQ(clicks, 1);
        ASSERT_TRUE(ui->click("go")) << "automation aims in UI units and reaches the same widget";
        EXPECT_EQ(clicks, 2);
    }
}

}  // namespace
}  // namespace glint
