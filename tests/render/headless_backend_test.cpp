// Headless backends share Mesa's one surfaceless EGL display: one going away must not take the others' contexts.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(HeadlessBackend, DestroyingOneLeavesTheOthersDrawing) {
    UiLoadResult loaded = Ui::loadString(R"(<ui width="32" height="16"><button material="gold" width="16" height="16"/></ui>)",
                                         "two_backends.xml");
    ASSERT_TRUE(loaded.ui);
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(32).specularLevels(3).build();
    ASSERT_TRUE(lighting) << lighting.error();
    Result<std::unique_ptr<RenderBackend>> kept = createHeadlessBackend({32, 16});
    ASSERT_TRUE(kept) << kept.error();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*kept.value());
    ASSERT_TRUE(renderer) << renderer.error();
    {
        Result<std::unique_ptr<RenderBackend>> other = createHeadlessBackend({8, 8});
        ASSERT_TRUE(other) << other.error();
    }
    const Result<bool> drawn = renderer.value()->render(*loaded.ui, *lighting.value());
    EXPECT_TRUE(drawn) << drawn.error();
}

}  // namespace
}  // namespace glint
