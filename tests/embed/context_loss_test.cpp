// The application's GL context going away under a Renderer built over ExternalContextBackend: the renderer says so
// naming the context and never touches the context current after it, the Ui and Lighting carry on, and a new
// Renderer over the new context draws the same frame. llvmpipe cannot reset a context, so these tests destroy and
// replace it, as an application does when its window or surface is recreated.
#include <glint/ExternalContextBackend.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "pixel_stats.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace glint {
namespace {

constexpr PixelSize kSize{120, 60};
constexpr const char* kMarkup = R"(<ui width="120" height="60">
  <row padding="8" spacing="8">
    <button material="chrome" width="48" height="44" text="Go"/>
    <button material="gold" width="48" height="44"/>
  </row>
</ui>)";

// The application's side: a context of its own (Glint's headless backend plays it) and Glint over it.
struct AppWindow {
    std::unique_ptr<RenderBackend> context;
    std::unique_ptr<ExternalContextBackend> glint;
    std::unique_ptr<Renderer> renderer;
};

AppWindow openAppWindow() {
    AppWindow window;
    Result<std::unique_ptr<RenderBackend>> context = createHeadlessBackend(kSize);
    if (!context) {
        ADD_FAILURE() << context.error();
        return window;
    }
    window.context = std::move(context).value();
    window.glint = std::move(createExternalContextBackend(kSize, window.context->framebuffer())).value();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*window.glint);
    if (!renderer) ADD_FAILURE() << renderer.error();
    else window.renderer = std::move(renderer).value();
    return window;
}

struct Scene {
    std::unique_ptr<Ui> ui = Ui::loadString(kMarkup, "context_loss.xml").ui;
    std::unique_ptr<Lighting> lighting = std::move(Lighting::Builder().reflectionWidth(64).build()).value();
};

Rgba8Image draw(Renderer& renderer, Scene& scene) {
    const Result<bool> drawn = renderer.render(*scene.ui, *scene.lighting);
    EXPECT_TRUE(drawn) << drawn.error();
    return renderer.readPixels();
}

void expectContextError(const Result<bool>& drawn) {
    ASSERT_FALSE(drawn) << "render over a lost context must fail";
    EXPECT_NE(drawn.error().find("external GL context"), std::string::npos) << drawn.error();
    EXPECT_NE(drawn.error().find("new Renderer"), std::string::npos) << drawn.error();
}

TEST(ContextLoss, DestroyedContextIsAnErrorAndANewRendererDrawsTheSameFrame) {
    Scene scene;
    ASSERT_TRUE(scene.ui && scene.lighting);
    AppWindow first = openAppWindow();
    ASSERT_TRUE(first.renderer);
    const Rgba8Image before = draw(*first.renderer, scene);

    first.context.reset();  // the application destroys its context; the renderer over it stays
    EXPECT_FALSE(first.renderer->render(*scene.ui, *scene.lighting)) << "no context is current";

    AppWindow second = openAppWindow();  // a new context: its names start over and collide with the old ones
    ASSERT_TRUE(second.renderer);
    const Result<bool> lost = first.renderer->render(*scene.ui, *scene.lighting);
    expectContextError(lost);
    if (!lost) std::printf("render over a destroyed context: %s\n", lost.error().c_str());
    EXPECT_TRUE(first.renderer->readPixels().empty()) << "reading a lost renderer's pixels must not touch GL";

    const Rgba8Image after = draw(*second.renderer, scene);
    EXPECT_EQ(test::maxChannelDifference(after, before), 0) << "the new renderer draws another frame";
    first.renderer.reset();  // must not delete the new context's objects, which carry the same names
    const Rgba8Image afterOldRendererWent = draw(*second.renderer, scene);
    EXPECT_EQ(test::maxChannelDifference(afterOldRendererWent, before), 0)
        << "destroying the old renderer damaged the new context's objects";
}

TEST(ContextLoss, AnotherContextCurrentIsAnErrorUntilTheRenderersOwnIsCurrentAgain) {
    Scene scene;
    ASSERT_TRUE(scene.ui && scene.lighting);
    AppWindow first = openAppWindow();
    ASSERT_TRUE(first.renderer);
    const Rgba8Image reference = draw(*first.renderer, scene);
    AppWindow second = openAppWindow();  // current now, with its own renderer's objects under the same names
    ASSERT_TRUE(second.renderer);

    expectContextError(first.renderer->render(*scene.ui, *scene.lighting));
    EXPECT_EQ(test::maxChannelDifference(draw(*second.renderer, scene), reference), 0);
    ASSERT_TRUE(first.context->makeCurrent());  // the application switches back: the first renderer draws again
    EXPECT_EQ(test::maxChannelDifference(draw(*first.renderer, scene), reference), 0);
}

}  // namespace
}  // namespace glint
