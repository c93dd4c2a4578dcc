#pragma once
// What most render tests set up: a UI from markup, lit, drawn through the headless backend, in the snapshot
// module's HeadlessScene (snapshot/snapshot.h opens one from a file, as `glint snap` does). A step that fails
// fails the test with its error and leaves the scene not ready; nothing is dereferenced after it.
#include "snapshot/snapshot.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace glint::test {

// `name` is the markup's file name in diagnostics; `size` the frame's, the UI's declared size when none.
// `lighting` defaults to the built-in studio with a 64-texel reflection map, which is enough for most tests.
// `devicePixelRatio` is the backend's (a HiDPI display's 2).
inline HeadlessScene openHeadlessScene(const std::string& markup, const std::string& name,
                                       std::optional<PixelSize> size = std::nullopt,
                                       const Lighting::Builder& lighting = Lighting::Builder().reflectionWidth(64),
                                       float devicePixelRatio = 1.0f) {
    HeadlessScene scene;
    UiLoadResult loaded = Ui::loadString(markup, name);
    EXPECT_TRUE(loaded.ui) << (loaded.diagnostics.empty() ? "" : formatDiagnostic(loaded.diagnostics[0]));
    scene.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.ui) return scene;
    Result<std::unique_ptr<Lighting>> lit = lighting.build();
    EXPECT_TRUE(lit) << lit.error();
    if (!lit) return scene;
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(size ? *size : loaded.ui->declaredSize(), devicePixelRatio);
    EXPECT_TRUE(backend) << backend.error();
    if (!backend) return scene;
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    EXPECT_TRUE(renderer) << renderer.error();
    if (!renderer) return scene;
    scene.ui = std::move(loaded.ui);
    scene.lighting = std::move(lit.value());
    scene.backend = std::move(backend.value());
    scene.renderer = std::move(renderer.value());
    return scene;
}

// One whole frame, read back; empty when the scene is not ready or the frame fails (the test fails too).
inline Rgba8Image drawOnce(HeadlessScene& scene) {
    if (!scene.ready()) return {};
    const Result<bool> drawn = scene.renderer->render(*scene.ui, *scene.lighting);
    EXPECT_TRUE(drawn) << drawn.error();
    return drawn ? scene.renderer->readPixels() : Rgba8Image{};
}

}  // namespace glint::test
