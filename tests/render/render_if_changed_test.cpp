// Renderer::renderIfChanged draws a frame only when it would differ from the last one: each thing a frame's
// pixels depend on is changed in turn and must make it draw, and an unchanged frame must not.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "snapshot/snapshot.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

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

struct Fixture : HeadlessScene {
    Fixture() : HeadlessScene(test::openHeadlessScene(kPanel, "render_if_changed.xml", PixelSize{160, 80})) {}
    // True when it drew, false when it skipped; an error fails the test.
    bool draws() {
        Result<bool> drawn = renderer->renderIfChanged(*ui, *lighting);
        EXPECT_TRUE(drawn) << drawn.error();
        return drawn && drawn.value();
    }
};

TEST(RenderIfChanged, DrawsOnlyWhatWouldDifferFromTheLastFrame) {
    Fixture f;
    ASSERT_TRUE(f.ready());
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

// A pulsing glow that data starts and stops: while it runs every frame differs and is drawn; once it stops, one
// frame gives the button its own glow back and then nothing is drawn at all.
TEST(RenderIfChanged, DrawsEachFrameWhileAnAnimationRunsAndNoneOnceItStops) {
    HeadlessScene scene = test::openHeadlessScene(R"(<ui width="120" height="80" legibility-guard="false">
  <data><value name="pulsing" type="boolean" default="true"/></data>
  <button id="glow" material="chrome" width="80" height="50" emission="#ff8040">
    <animation property="emission-strength" from="0" to="1.5" duration="1.2s" easing="ease-in-out"
               repeat="infinite" direction="alternate" running="{pulsing}"/>
  </button>
</ui>)", "pulse.xml");
    ASSERT_TRUE(scene.ready());
    const auto framesDrawn = [&](int frames) {
        int drawn = 0;
        for (int i = 0; i < frames; ++i) {
            scene.ui->update(1.0 / 60.0);
            const Result<bool> frame = scene.renderer->renderIfChanged(*scene.ui, *scene.lighting);
            EXPECT_TRUE(frame) << frame.error();
            drawn += frame && frame.value() ? 1 : 0;
        }
        return drawn;
    };
    EXPECT_EQ(framesDrawn(1), 1) << "the first frame";
    const int running = framesDrawn(120);
    ASSERT_TRUE(scene.ui->setData("pulsing", false));
    const int stopping = framesDrawn(1);
    const int stopped = framesDrawn(120);
    std::printf("frames drawn of 120 while the glow pulses: %d; when it stops: %d; of 120 after: %d\n", running, stopping,
                stopped);
    EXPECT_EQ(running, 120);
    EXPECT_EQ(stopping, 1);
    EXPECT_EQ(stopped, 0);
}

// The centre of the widget `id` on screen, found as a pointer would find it.
std::pair<float, float> centreOf(const Ui& ui, const std::string& id) {
    const PixelSize size = ui.declaredSize();
    float sumX = 0.0f, sumY = 0.0f, hits = 0.0f;
    for (int y = 0; y < size.height; y += 2) {
        for (int x = 0; x < size.width; x += 2) {
            if (ui.hitTest(static_cast<float>(x), static_cast<float>(y)) != id) continue;
            sumX += static_cast<float>(x), sumY += static_cast<float>(y), hits += 1.0f;
        }
    }
    return hits > 0.0f ? std::pair{sumX / hits, sumY / hits} : std::pair{-1.0f, -1.0f};
}

using Change = std::pair<std::string, std::function<void(Ui&)>>;

// One copy of a sample redrawn after each change by renderIfChanged, which draws again only the part that
// changed, and another drawn whole by render(): the frames must be the same. Returns the largest share of the
// frame each change redrew (0 where the change left the frame as it was).
std::vector<float> expectPartialRedrawsGiveTheWholeFrame(const std::string& sample, const std::vector<Change>& changes) {
    // Each as `glint snap` opens it: the UI laid out, its own lighting, a headless backend and a renderer.
    SnapshotRequest request;
    request.uiPath = test::sourcePath(sample);
    HeadlessScene partialScene = openHeadlessScene(request);
    HeadlessScene wholeScene = openHeadlessScene(request);
    EXPECT_TRUE(partialScene.ready() && wholeScene.ready()) << sample << ": " << partialScene.error;
    if (!partialScene.ready() || !wholeScene.ready()) return {};
    Ui& partialUi = *partialScene.ui;
    Ui& wholeUi = *wholeScene.ui;
    Renderer* const partial = partialScene.renderer.get();
    Renderer* const whole = wholeScene.renderer.get();
    EXPECT_TRUE(partial->renderIfChanged(partialUi, *partialScene.lighting));
    EXPECT_TRUE(whole->render(wholeUi, *wholeScene.lighting));
    std::vector<float> shares;
    for (const auto& [name, change] : changes) {
        change(partialUi);
        change(wholeUi);
        partialUi.update(1.0);  // past every transition
        wholeUi.update(1.0);
        const Result<bool> drawn = partial->renderIfChanged(partialUi, *partialScene.lighting);
        EXPECT_TRUE(drawn) << sample << ": " << name << ": " << drawn.error();
        const float share = drawn && drawn.value() ? partial->lastRedrawnShare() : 0.0f;
        shares.push_back(share);
        const Rgba8Image a = partial->readPixels();
        EXPECT_TRUE(whole->render(wholeUi, *wholeScene.lighting));
        const Rgba8Image b = whole->readPixels();
        EXPECT_EQ(a.width(), b.width());
        if (a.width() != b.width() || a.height() != b.height()) return shares;
        int worst = 0;
        long differing = 0;
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                const Rgba8 p = a.at(x, y), q = b.at(x, y);
                const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
                worst = std::max(worst, d);
                differing += d > 0 ? 1 : 0;
            }
        }
        std::printf("%s, %-22s scene redrawn over %5.1f%% of the frame; %ld pixels differ from the whole frame, largest %d/255\n",
                    sample.c_str(), name.c_str(), 100.0f * share, differing, worst);
        EXPECT_EQ(worst, 0) << sample << ": " << name;
    }
    return shares;
}

// Glass reads what is under it: the play button sits on the showcase's frosted panel, so its changes redraw the
// panel and what is on it, and guarded text measures what is beneath it.
TEST(RenderIfChanged, ChangesOverGlassGiveTheWholeFrame) {
    const auto pointer = [](PointerEvent::Type type) {
        return [type](Ui& ui) { ui.handlePointer({type, 360.0f, 177.0f}); };
    };
    expectPartialRedrawsGiveTheWholeFrame(
        "samples/showcase/showcase.xml",
        {{"hover play", pointer(PointerEvent::Type::Move)},
         {"press play", pointer(PointerEvent::Type::Press)},
         {"release play", pointer(PointerEvent::Type::Release)},
         {"leave", [](Ui& ui) { ui.handlePointer({PointerEvent::Type::Leave, 0.0f, 0.0f}); }},
         {"repeat on", [](Ui& ui) { (void)ui.setProperty("repeat", "checked", "true"); }},
         {"volume 0.2", [](Ui& ui) { (void)ui.setProperty("volume", "value", "0.2"); }},
         {"focus", [](Ui& ui) { ui.handleKey(NavigationKey::Tab); }}});
}

// Without glass a toggle or a slider redraws a small part of the frame (with any guarded label its part reaches,
// which measures what is beneath it); pressing a button moves the focus to it (a pointer's focus shows no ring:
// the button's press is the part); Tab brings the ring to the next control and moves it on, redrawing where it was
// and is; two changes in different panels redraw each its own
// part; a button hidden and shown again redraws where it was and is (the row's other buttons stay put).
TEST(RenderIfChanged, LocalChangesRedrawTheirPartAndGiveTheWholeFrame) {
    const auto pressAway = [](PointerEvent::Type type) {
        return [type](Ui& ui) {
            const auto [x, y] = centreOf(ui, "scene-away");
            ui.handlePointer({type, x, y});
        };
    };
    const std::vector<float> shares = expectPartialRedrawsGiveTheWholeFrame(
        "samples/dashboard/dashboard.xml",
        {{"hall on", [](Ui& ui) { (void)ui.setProperty("hall", "checked", "true"); }},
         {"kitchen off", [](Ui& ui) { (void)ui.setProperty("kitchen", "checked", "false"); }},
         {"temperature 0.2", [](Ui& ui) { (void)ui.setProperty("target-temperature", "value", "0.2"); }},
         {"hover away", pressAway(PointerEvent::Type::Move)},
         {"press away", pressAway(PointerEvent::Type::Press)},
         {"release away", pressAway(PointerEvent::Type::Release)},
         {"focus", [](Ui& ui) { ui.handleKey(NavigationKey::Tab); }},
         {"focus next", [](Ui& ui) { ui.handleKey(NavigationKey::Tab); }},
         {"hall off, budget 0.3", [](Ui& ui) {
              (void)ui.setProperty("hall", "checked", "false");
              (void)ui.setProperty("budget", "value", "0.3");
          }},
         {"night hidden", [](Ui& ui) { (void)ui.setProperty("scene-night", "visible", "false"); }},
         {"night shown", [](Ui& ui) { (void)ui.setProperty("scene-night", "visible", "true"); }}});
    ASSERT_EQ(shares.size(), 11u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_GT(shares[i], 0.0f) << "a toggle or a slider changes the frame";
        EXPECT_LT(shares[i], 0.1f) << "a toggle or a slider redraws its own part";
    }
    EXPECT_LT(shares[4], 0.5f) << "the press";
    EXPECT_LT(shares[6], 0.5f) << "the focus ring that Tab brings";
    EXPECT_LT(shares[7], 0.5f) << "the focus ring moving to the next control";
    EXPECT_GT(shares[8], 0.0f);
    EXPECT_LT(shares[8], shares[0] + shares[2] + 0.01f) << "two changes apart redraw their own parts, not the box around both";
    for (std::size_t i = 9; i < 11; ++i) {
        EXPECT_GT(shares[i], 0.0f);
        EXPECT_LT(shares[i], 0.2f) << "a widget that goes or comes redraws where it was or is, not the frame";
    }
}

// A glass group's members moving together and apart, and its spacing changing: each change draws a frame, and it is
// the one drawn whole.
TEST(RenderIfChanged, AGlassGroupMergingAndPartingGivesTheWholeFrame) {
    const auto spacing = [](const char* id, const char* value) {
        return [id, value](Ui& ui) { (void)ui.setProperty(id, "spacing", value); };
    };
    const std::vector<float> shares = expectPartialRedrawsGiveTheWholeFrame(
        "samples/control-centre/control-centre-drops.xml",
        {{"closer", spacing("drops", "30")},
         {"touching", spacing("drops", "18")},
         {"fused", spacing("drops", "0")},
         {"group spacing 40", spacing("media", "40")},
         {"apart again", spacing("drops", "56")}});
    ASSERT_EQ(shares.size(), 5u);
    for (const float share : shares) EXPECT_GT(share, 0.0f);
}

}  // namespace
}  // namespace glint
