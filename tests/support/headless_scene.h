#pragma once
// What most render tests set up: a UI from markup, lit, drawn through the headless backend. A step that fails
// fails the test with its error and leaves the scene not ready; nothing is dereferenced after it.
#include <glint/Lighting.h>
#include <glint/RenderBackend.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

namespace glint::test {

struct HeadlessScene {
    std::unique_ptr<Ui> ui;
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<RenderBackend> backend;
    std::unique_ptr<Renderer> renderer;

    bool ready() const { return ui && lighting && backend && renderer; }

    // One whole frame, read back; empty when the scene is not ready or the frame fails (the test fails too).
    Rgba8Image draw() {
        if (!ready()) return {};
        const Result<bool> drawn = renderer->render(*ui, *lighting);
        EXPECT_TRUE(drawn) << drawn.error();
        return drawn ? renderer->readPixels() : Rgba8Image{};
    }
};

// `name` is the markup's file name in diagnostics; `size` the frame's, the UI's declared size when none.
// `lighting` defaults to the built-in studio with a 64-texel reflection map, which is enough for most tests.
inline HeadlessScene openHeadlessScene(const std::string& markup, const std::string& name,
                                       std::optional<PixelSize> size = std::nullopt,
                                       const Lighting::Builder& lighting = Lighting::Builder().reflectionWidth(64)) {
    HeadlessScene scene;
    UiLoadResult loaded = Ui::loadString(markup, name);
    EXPECT_TRUE(loaded.ui) << (loaded.diagnostics.empty() ? "" : formatDiagnostic(loaded.diagnostics[0]));
    if (!loaded.ui) return scene;
    Result<std::unique_ptr<Lighting>> lit = lighting.build();
    EXPECT_TRUE(lit) << lit.error();
    if (!lit) return scene;
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(size ? *size : loaded.ui->declaredSize());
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

}  // namespace glint::test
