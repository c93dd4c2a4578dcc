// Renderer::renderIfChanged draws a frame only when it would differ from the last one: each thing a frame's
// pixels depend on is changed in turn and must make it draw, and an unchanged frame must not.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include <gtest/gtest.h>

#include <cstring>

namespace glint {
namespace {

constexpr const char* kPanel = R"(<ui width="160" height="80" legibility-guard="false">
  <row padding="10" spacing="10">
    <button id="play" material="chrome" width="60" height="60">
      <state name="hovered" tint="#ffc080"/>
      <transition property="tint" duration="100ms"/>
    </button>
    <toggle id="loop" width="60" height="30"/>
  </row>
</ui>)";

struct Fixture {
    std::unique_ptr<Ui> ui;
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<RenderBackend> backend;
    std::unique_ptr<Renderer> renderer;

    Fixture() {
        UiLoadResult loaded = Ui::loadString(kPanel, "render_if_changed.xml");
        EXPECT_TRUE(loaded.ui);
        ui = std::move(loaded.ui);
        Result<std::unique_ptr<Lighting>> built = Lighting::Builder().reflectionWidth(64).build();
        EXPECT_TRUE(built) << built.error();
        lighting = std::move(built.value());
        Result<std::unique_ptr<RenderBackend>> headless = createHeadlessBackend({160, 80});
        EXPECT_TRUE(headless) << headless.error();
        backend = std::move(headless.value());
        Result<std::unique_ptr<Renderer>> created = Renderer::create(*backend);
        EXPECT_TRUE(created) << created.error();
        renderer = std::move(created.value());
    }
    // True when it drew, false when it skipped; an error fails the test.
    bool draws() {
        Result<bool> drawn = renderer->renderIfChanged(*ui, *lighting);
        EXPECT_TRUE(drawn) << drawn.error();
        return drawn && drawn.value();
    }
};

TEST(RenderIfChanged, DrawsOnlyWhatWouldDifferFromTheLastFrame) {
    Fixture f;
    ASSERT_TRUE(f.ui && f.lighting && f.renderer);
    EXPECT_TRUE(f.draws()) << "the first frame";
    const Rgba8Image first = f.renderer->readPixels();
    EXPECT_FALSE(f.draws()) << "nothing changed";
    f.ui->update(0.5);
    EXPECT_FALSE(f.draws()) << "time passing without a transition changes nothing";
    EXPECT_EQ(std::memcmp(f.renderer->readPixels().data(), first.data(), sizeof(Rgba8) * 160 * 80), 0)
        << "a skipped frame leaves the last one in the framebuffer";

    ASSERT_TRUE(f.ui->setProperty("loop", "checked", "true"));
    EXPECT_TRUE(f.draws()) << "a property";
    EXPECT_FALSE(f.draws());

    f.ui->handlePointer({PointerEvent::Type::Move, 40.0f, 40.0f});
    f.ui->update(0.04);
    EXPECT_TRUE(f.draws()) << "hovering the button starts its tint's transition";
    f.ui->update(0.04);
    EXPECT_TRUE(f.draws()) << "each step of a running transition";
    f.ui->update(0.04);
    EXPECT_TRUE(f.draws()) << "the transition's last step";
    f.ui->update(0.04);
    EXPECT_FALSE(f.draws()) << "the transition has ended";

    f.lighting->setOrientation(Orientation::fromYawPitchRoll({10.0f, 0.0f, 0.0f}));
    EXPECT_TRUE(f.draws()) << "the device turned";
    EXPECT_FALSE(f.draws());

    RadianceImage red(64, 32, glm::vec3(1.0f, 0.1f, 0.1f));
    f.lighting->submit(red.view(), Orientation());
    EXPECT_TRUE(f.draws()) << "a new map set";
    EXPECT_FALSE(f.draws());

    f.renderer->setOverlayText({"fps"});
    EXPECT_TRUE(f.draws()) << "the overlay";
    EXPECT_FALSE(f.draws());
    f.renderer->setOverlayImage(Rgba8Image(4, 4));
    EXPECT_TRUE(f.draws()) << "the overlay picture";
    EXPECT_FALSE(f.draws());

    ASSERT_TRUE(f.renderer->render(*f.ui, *f.lighting)) << "render() always draws";
    EXPECT_FALSE(f.draws()) << "render() counts as the last frame drawn";
}

}  // namespace
}  // namespace glint
