// "No frame mixes maps from two environment updates": a thread publishes uniform environments, each in a colour
// that codes its update number, while the render thread draws a mirror (lit only by the specular chain) beside a
// matte surface (lit only by the diffuse map). A frame that took one map from one update and the other from
// another would show two codes.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>

namespace glint {
namespace {

constexpr const char* kMirrorAndMatte = R"(<ui width="64" height="32" background="#000000" bloom="0" legibility-guard="false">
  <lighting tone-mapping="clamp"/>
  <materials>
    <material name="mirror" metallic="true" specular="#ffffff" roughness="0"/>
    <material name="matte" metallic="false" albedo="#ffffff" specular="#000000" roughness="1"/>
  </materials>
  <row padding="4" spacing="8">
    <button material="mirror" width="24" height="24" bevel="flat" curvature="0" corner-radius="0"/>
    <button material="matte" width="24" height="24" bevel="flat" curvature="0" corner-radius="0"/>
  </row>
</ui>)";
constexpr int kMirrorX = 16, kMatteX = 48, kCentreY = 16;

// Update n is drawn in one of the seven non-black colours whose channels are each off or on; neighbouring updates
// always differ.
int colourCode(std::uint64_t update) { return static_cast<int>(update % 7) + 1; }

RadianceImage uniformEnvironment(int code) {
    const float on = 0.6f;
    return RadianceImage(32, 16, glm::vec3((code & 1) ? on : 0.0f, (code & 2) ? on : 0.0f, (code & 4) ? on : 0.0f));
}

// The code a pixel shows: a channel is on when it is more than half the brightest one.
int codeOf(const Rgba8& pixel) {
    const int brightest = std::max({pixel.r, pixel.g, pixel.b});
    if (brightest < 40) return 0;
    return (2 * pixel.r > brightest ? 1 : 0) | (2 * pixel.g > brightest ? 2 : 0) | (2 * pixel.b > brightest ? 4 : 0);
}

TEST(MapConsistency, MirrorAndMatteAlwaysShowTheSameEnvironmentUpdate) {
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(32).specularLevels(3).build();
    ASSERT_TRUE(lighting) << lighting.error();
    Lighting& shared = *lighting.value();
    shared.submit(uniformEnvironment(colourCode(0)).view(), Orientation{});
    UiLoadResult loaded = Ui::loadString(kMirrorAndMatte, "mirror_and_matte.xml");
    ASSERT_TRUE(loaded.ui);
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({64, 32});
    ASSERT_TRUE(backend) << backend.error();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    ASSERT_TRUE(renderer) << renderer.error();

    std::atomic<bool> stop{false};
    std::atomic<std::uint64_t> published{0};
    std::thread submitter([&] {
        for (std::uint64_t update = 1; !stop.load(); ++update) {
            shared.submit(uniformEnvironment(colourCode(update)).view(), Orientation{});
            published.store(update);
        }
    });

    constexpr int kFrames = 400;
    int mixed = 0, changes = 0, previous = -1;
    for (int frame = 0; frame < kFrames; ++frame) {
        const Result<bool> drawn = renderer.value()->render(*loaded.ui, shared);
        ASSERT_TRUE(drawn) << drawn.error();
        const Rgba8Image image = renderer.value()->readPixels();
        const int mirror = codeOf(image.at(kMirrorX, kCentreY));
        const int matte = codeOf(image.at(kMatteX, kCentreY));
        if (mirror != matte) {
            ++mixed;
            ADD_FAILURE() << "frame " << frame << ": the mirror shows update code " << mirror << ", the matte surface "
                          << matte;
        }
        EXPECT_NE(mirror, 0) << "frame " << frame << ": the mirror is dark";
        changes += mirror != previous;
        previous = mirror;
    }
    stop.store(true);
    submitter.join();
    std::printf("%d frames, %llu environment updates, %d changes of colour seen, %d mixed frames\n", kFrames,
                static_cast<unsigned long long>(published.load()), changes, mixed);
    EXPECT_GT(changes, 20) << "too few updates reached the frames for the test to mean anything";
}

}  // namespace
}  // namespace glint
