// The embedding API as an application uses it: typed data, handlers, rendering over a context the application
// owns, and every misuse answered with an error value, not a crash.
#include <glint/ExternalContextBackend.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>
#include <glint/Version.h>

#include "pixel_stats.h"
#include "test_paths.h"

#include <EGL/egl.h>
#include <GLES3/gl3.h>
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

namespace glint {
namespace {

static_assert(GLINT_VERSION_NUMBER == GLINT_VERSION_MAJOR * 10000 + GLINT_VERSION_MINOR * 100 + GLINT_VERSION_PATCH);

TEST(EmbedVersion, LibraryReportsTheVersionOfItsHeaders) { EXPECT_STREQ(libraryVersion(), GLINT_VERSION_STRING); }

constexpr const char* kMarkup = R"(<ui width="200" height="100">
  <data>
    <value name="player.volume" type="number" default="0.25"/>
    <value name="player.title" type="text" default="Night Drive"/>
    <value name="player.shuffle" type="boolean" default="false"/>
  </data>
  <row padding="10" spacing="10">
    <button id="play" width="80" height="40" on-click="play"/>
    <slider id="volume" width="80" height="20" value="{player.volume}"/>
  </row>
</ui>)";

std::unique_ptr<Ui> loadMarkup() {
    UiLoadResult loaded = Ui::loadString(kMarkup, "embed.xml");
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    return std::move(loaded.ui);
}

TEST(EmbedData, SetDataChangesTheValueAndTheBoundProperty) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    const Result<bool> set = ui->setData("player.volume", 0.75);
    ASSERT_TRUE(set) << set.error();
    const Result<UiDataValue> value = ui->data("player.volume");
    ASSERT_TRUE(value) << value.error();
    EXPECT_EQ(std::get<double>(value.value()), 0.75);
    const Result<std::string> slider = ui->property("volume", "value");
    ASSERT_TRUE(slider) << slider.error();
    EXPECT_EQ(std::stod(slider.value()), 0.75) << "the binding {player.volume} did not carry the value to the slider";
}

TEST(EmbedData, TextAndBooleanValuesKeepTheirTypes) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->setData("player.title", "Day Walk")) << "a string literal must set text, not a boolean";
    ASSERT_TRUE(ui->setData("player.shuffle", true));
    EXPECT_EQ(std::get<std::string>(ui->data("player.title").value()), "Day Walk");
    EXPECT_TRUE(std::get<bool>(ui->data("player.shuffle").value()));
}

TEST(EmbedData, SetDataOnAnUndeclaredPathIsAnErrorNamingThePath) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    const Result<bool> set = ui->setData("player.speed", 1.0);
    ASSERT_FALSE(set);
    EXPECT_NE(set.error().find("player.speed"), std::string::npos) << set.error();
    const Result<UiDataValue> read = ui->data("player.speed");
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().find("player.speed"), std::string::npos) << read.error();
}

TEST(EmbedData, AMisspeltPathGetsTheNearestDeclaredOneAndAnUnknownOneSaysHowToDeclareIt) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->setData("player.volum", 1.0).error(), "no data 'player.volum' is declared; did you mean 'player.volume'?");
    EXPECT_EQ(ui->data("player.titel").error(), "no data 'player.titel' is declared; did you mean 'player.title'?");
    EXPECT_EQ(ui->setData("thermo.target", 19.0).error(),
              "no data 'thermo.target' is declared; markup declares it in <data> with <value name=\"thermo.target\" "
              "type=\"...\"/>");
}

// Any number type sets a number; the model keeps what it is given, and the user's input brings it back into the
// bound slider's range.
TEST(EmbedData, IntegersSetNumbersAndTheModelKeepsANumberOutsideTheSlidersRange) {
    UiLoadResult loaded = Ui::loadString(R"(<ui width="200" height="60">
  <data><value name="thermo.target" type="number" default="20"/></data>
  <slider id="target" width="180" height="40" minimum="5" maximum="30" value="{thermo.target}"/>
</ui>)", "thermo.xml");
    ASSERT_TRUE(loaded.ui) << (loaded.diagnostics.empty() ? "" : formatDiagnostic(loaded.diagnostics.front()));
    Ui& ui = *loaded.ui;
    ASSERT_TRUE(ui.setData("thermo.target", 19));
    EXPECT_EQ(std::get<double>(ui.data("thermo.target").value()), 19.0);
    ASSERT_TRUE(ui.setData("thermo.target", 21.5f));
    EXPECT_EQ(std::get<double>(ui.data("thermo.target").value()), 21.5);
    ASSERT_TRUE(ui.setData("thermo.target", std::uint8_t{7}));
    EXPECT_EQ(std::get<double>(ui.data("thermo.target").value()), 7.0);

    ASSERT_TRUE(ui.setData("thermo.target", 99));
    EXPECT_EQ(std::get<double>(ui.data("thermo.target").value()), 99.0);
    EXPECT_EQ(ui.property("target", "value").value(), "99");
    ASSERT_TRUE(ui.drag("target", {0.9f, 0.5f}, {0.95f, 0.5f}));
    const double dragged = std::get<double>(ui.data("thermo.target").value());
    EXPECT_GE(dragged, 5.0);
    EXPECT_LE(dragged, 30.0);
}

TEST(EmbedData, SetDataOfTheWrongTypeIsAnErrorAndChangesNothing) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    const Result<bool> set = ui->setData("player.volume", std::string("loud"));
    ASSERT_FALSE(set);
    EXPECT_NE(set.error().find("number"), std::string::npos) << set.error();
    EXPECT_EQ(std::get<double>(ui->data("player.volume").value()), 0.25);
}

TEST(EmbedData, ObserverHearsEachChangeUntilUnobserved) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    std::vector<double> heard;
    const Ui::ObserverId id = ui->observeData("player.volume", [&](const UiDataValue& value) {
        heard.push_back(std::get<double>(value));
    });
    ASSERT_TRUE(ui->setData("player.volume", 0.5));
    ASSERT_TRUE(ui->setData("player.volume", 0.5));  // the same value tells nobody
    ui->unobserveData(id);
    ASSERT_TRUE(ui->setData("player.volume", 0.9));
    EXPECT_EQ(heard, std::vector<double>{0.5});
}

TEST(EmbedHandlers, ClickCallsTheRegisteredHandlerWithTheEventAndWidgetId) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    std::vector<UiEvent> events;
    ui->registerHandler("play", [&](const UiEvent& event) { events.push_back(event); });
    ui->layout({200, 100});
    const Result<UiRect> play = ui->frameOf("play");
    ASSERT_TRUE(play) << play.error();
    const float x = play.value().x + 0.5f * play.value().width, y = play.value().y + 0.5f * play.value().height;
    ui->handlePointer({PointerEvent::Type::Move, x, y});
    ui->handlePointer({PointerEvent::Type::Press, x, y});
    EXPECT_TRUE(ui->handlePointer({PointerEvent::Type::Release, x, y}));
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].name, "click");
    EXPECT_EQ(events[0].widgetId, "play");
    EXPECT_TRUE(ui->unregisterHandler("play"));
    EXPECT_FALSE(ui->unregisterHandler("play")) << "a second unregister must report that nothing was registered";
}

TEST(EmbedHandlers, HandlersAndObserversSurviveAReload) {
    const std::string path = test::outputPath("embed/reload.xml");
    std::ofstream(path) << kMarkup;
    UiLoadResult loaded = Ui::loadFile(path);
    ASSERT_TRUE(loaded.ui);
    Ui& ui = *loaded.ui;
    int clicks = 0, changes = 0;
    ui.registerHandler("play", [&](const UiEvent&) { ++clicks; });
    ui.observeData("player.volume", [&](const UiDataValue&) { ++changes; });
    ASSERT_TRUE(ui.setData("player.volume", 0.5));
    const std::vector<Diagnostic> diagnostics = ui.reload();
    EXPECT_FALSE(hasErrors(diagnostics));
    EXPECT_EQ(std::get<double>(ui.data("player.volume").value()), 0.5) << "the reload lost the application's value";
    ASSERT_TRUE(ui.setData("player.volume", 0.6));
    EXPECT_EQ(changes, 2);
    ASSERT_TRUE(ui.click("play"));
    EXPECT_EQ(clicks, 1);
}

TEST(EmbedMisuse, EmptyHandlerOrObserverIsIgnoredNotCalled) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->observeData("player.volume", {}), 0u);
    EXPECT_TRUE(ui->setData("player.volume", 0.5)) << "an empty observer must not be called";
    ui->registerHandler("play", [](const UiEvent&) {});
    ui->registerHandler("play", {});
    EXPECT_FALSE(ui->unregisterHandler("play")) << "an empty handler must unregister the name";
    EXPECT_TRUE(ui->click("play"));
}

TEST(EmbedMisuse, PropertyOfAnUnknownIdIsAnErrorNamingTheId) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    const Result<bool> set = ui->setProperty("stop", "opacity", "0.5");
    ASSERT_FALSE(set);
    EXPECT_NE(set.error().find("stop"), std::string::npos) << set.error();
    EXPECT_FALSE(ui->property("stop", "opacity"));
}

TEST(EmbedMisuse, MisspeltIdsPropertiesAndMaterialsGetTheNearestName) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->setProperty("paly", "opacity", "0.5").error(), "no widget with id 'paly'; did you mean 'play'?");
    EXPECT_EQ(ui->property("volme", "value").error(), "no widget with id 'volme'; did you mean 'volume'?");
    EXPECT_EQ(ui->setProperty("play", "opacty", "0.5").error(),
              "<button id=\"play\"> has no property 'opacty'; did you mean 'opacity'?");
    EXPECT_EQ(ui->setProperty("play", "material", "crome").error(), "unknown material 'crome'; did you mean 'chrome'?");
}

TEST(EmbedMisuse, PropertyValueOfTheWrongTypeIsAnError) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    const Result<bool> set = ui->setProperty("volume", "value", "loud");
    ASSERT_FALSE(set);
    EXPECT_NE(set.error().find("loud"), std::string::npos) << set.error();
}

TEST(EmbedMisuse, MissingUiFileGivesADiagnosticAndNoUi) {
    UiLoadResult loaded = Ui::loadFile(test::sourcePath("samples/no-such-file.xml"));
    EXPECT_FALSE(loaded.ui);
    ASSERT_TRUE(hasErrors(loaded.diagnostics));
    const Diagnostic& d = loaded.diagnostics.front();
    EXPECT_TRUE(d.file.find("no-such-file.xml") != std::string::npos ||
                d.message.find("no-such-file.xml") != std::string::npos)
        << "the diagnostic does not name the missing file: " << formatDiagnostic(d);
}

TEST(EmbedBackend, SizeOutsideTheRangeIsAnError) {
    EXPECT_FALSE(createExternalContextBackend({0, 100}));
    EXPECT_FALSE(createExternalContextBackend({100, 20000}));
    Result<std::unique_ptr<ExternalContextBackend>> backend = createExternalContextBackend({64, 32});
    ASSERT_TRUE(backend) << backend.error();
    EXPECT_FALSE(backend.value()->resize({-1, 5}));
    EXPECT_EQ(backend.value()->framebufferSize().width, 64) << "a refused resize must keep the previous size";
    ASSERT_TRUE(backend.value()->resize({48, 24}));
    EXPECT_EQ(backend.value()->framebufferSize().height, 24);
}

TEST(EmbedBackend, RendererWithNoCurrentContextIsAnError) {
    if (EGLDisplay display = eglGetCurrentDisplay(); display != EGL_NO_DISPLAY) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    Result<std::unique_ptr<ExternalContextBackend>> backend = createExternalContextBackend({64, 32});
    ASSERT_TRUE(backend);
    EXPECT_FALSE(backend.value()->makeCurrent());
    EXPECT_EQ(backend.value()->description(), "external GL context (none is current on this thread)");
    const Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    ASSERT_FALSE(renderer);
    EXPECT_EQ(renderer.error(), "no GL context is current on this thread: the external context backend draws with "
                                "the application's context, so make it current before Renderer::create and every "
                                "render");

    // Once the application makes a context current, the description names its renderer, whoever made it current.
    Result<std::unique_ptr<RenderBackend>> application = createHeadlessBackend({64, 32});
    ASSERT_TRUE(application) << application.error();
    ASSERT_TRUE(application.value()->makeCurrent());
    const std::string described = backend.value()->description();
    EXPECT_EQ(described.find("none is current"), std::string::npos) << described;
    EXPECT_NE(described.find(reinterpret_cast<const char*>(glGetString(GL_RENDERER))), std::string::npos) << described;
}

// Builder::from carries what a UI's <lighting> asks for into the maps it bakes.
TEST(EmbedLighting, BuilderFromTheUisDeclarationBakesWhatItAsks) {
    UiLoadResult loaded = Ui::loadString(
        R"(<ui><lighting source="default" reflection-size="64" specular-levels="3" diffuse="sh9"/></ui>)", "l.xml");
    ASSERT_TRUE(loaded.ui);
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder::from(loaded.ui->lighting()).build();
    ASSERT_TRUE(lighting) << lighting.error();
    const std::shared_ptr<const EnvironmentMaps> maps = lighting.value()->maps();
    EXPECT_EQ(maps->reflection().width(), 64);
    EXPECT_EQ(maps->specular.size(), 3u);
    EXPECT_EQ(maps->diffuseMethod, DiffuseMethod::Sh9);
    EXPECT_EQ(lighting.value()->sourceSpec(), "default");
}

// The application's context and framebuffer: Glint's headless backend plays the application here.
struct AppContext {
    std::unique_ptr<RenderBackend> context;
    std::unique_ptr<ExternalContextBackend> external;
};

AppContext makeAppContext(PixelSize size) {
    Result<std::unique_ptr<RenderBackend>> context = createHeadlessBackend(size);
    if (!context) {
        ADD_FAILURE() << context.error();
        return {};
    }
    Result<std::unique_ptr<ExternalContextBackend>> external =
        createExternalContextBackend(size, context.value()->framebuffer());
    if (!external) ADD_FAILURE() << external.error();
    return {std::move(context).value(), external ? std::move(external).value() : nullptr};
}

TEST(EmbedBackend, FrameDrawnThroughTheAppContextMatchesTheHeadlessBackend) {
    std::unique_ptr<Ui> ui = loadMarkup();
    ASSERT_TRUE(ui);
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(64).build();
    ASSERT_TRUE(lighting) << lighting.error();
    AppContext app = makeAppContext({200, 100});
    ASSERT_TRUE(app.external);

    Result<std::unique_ptr<Renderer>> direct = Renderer::create(*app.context);
    ASSERT_TRUE(direct) << direct.error();
    ASSERT_TRUE(direct.value()->render(*ui, *lighting.value()));
    const Rgba8Image expected = direct.value()->readPixels();

    Result<std::unique_ptr<Renderer>> embedded = Renderer::create(*app.external);
    ASSERT_TRUE(embedded) << embedded.error();
    EXPECT_NE(app.external->description().find("external"), std::string::npos) << app.external->description();
    const Result<bool> drawn = embedded.value()->render(*ui, *lighting.value());
    ASSERT_TRUE(drawn) << drawn.error();
    const Rgba8Image actual = embedded.value()->readPixels();
    ASSERT_EQ(actual.width(), 200);
    const int difference = test::maxChannelDifference(actual, expected);
    EXPECT_EQ(difference, 0) << "max channel difference " << difference << " (bound 0)";
    const test::RegionStats stats = test::regionStats(actual, 0, 0, 200, 100);
    EXPECT_GT(stats.maxLuma - stats.minLuma, 20.0) << "the frame is flat";
}

// A UI, a small lighting and a renderer over the application's context: where the embedding tests start.
struct EmbeddedScene {
    std::unique_ptr<Ui> ui;
    std::unique_ptr<Lighting> lighting;
    AppContext app;
    std::unique_ptr<Renderer> renderer;  // null when any step failed (reported)
};

EmbeddedScene makeEmbeddedScene() {
    EmbeddedScene scene;
    scene.ui = loadMarkup();
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(64).build();
    if (!scene.ui || !lighting) {
        ADD_FAILURE() << (lighting ? "the UI did not load" : lighting.error());
        return scene;
    }
    scene.lighting = std::move(lighting).value();
    scene.app = makeAppContext({200, 100});
    if (!scene.app.external) return scene;
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*scene.app.external);
    if (!renderer) {
        ADD_FAILURE() << renderer.error();
        return scene;
    }
    scene.renderer = std::move(renderer).value();
    return scene;
}

// An application framebuffer that keeps Glint's frame: a slider moved redraws only its part, and the frame is
// the one a whole render gives; another framebuffer holds another frame, so the first frame into it is whole.
TEST(EmbedBackend, AKeptFramebufferGetsOnlyWhatChangedAndStaysTheWholeFrame) {
    EmbeddedScene scene = makeEmbeddedScene();
    ASSERT_TRUE(scene.renderer);
    scene.app.external->setKeepsFramebuffer(true);
    Renderer& renderer = *scene.renderer;
    ASSERT_TRUE(renderer.renderIfChanged(*scene.ui, *scene.lighting));
    ASSERT_TRUE(scene.ui->setProperty("volume", "value", "0.8"));
    const Result<bool> drawn = renderer.renderIfChanged(*scene.ui, *scene.lighting);
    ASSERT_TRUE(drawn && drawn.value());
    EXPECT_GT(renderer.lastRedrawnShare(), 0.0f);
    EXPECT_LT(renderer.lastRedrawnShare(), 0.6f) << "the slider's part";
    const Rgba8Image partial = renderer.readPixels();
    ASSERT_TRUE(renderer.render(*scene.ui, *scene.lighting));
    const int difference = test::maxChannelDifference(partial, renderer.readPixels());
    EXPECT_EQ(difference, 0) << "max channel difference " << difference << " (bound 0)";

    GLuint other = 0, color = 0;
    glGenFramebuffers(1, &other);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 200, 100);
    glBindFramebuffer(GL_FRAMEBUFFER, other);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    scene.app.external->setFramebuffer(other);
    ASSERT_TRUE(scene.ui->setProperty("volume", "value", "0.3"));
    ASSERT_TRUE(renderer.renderIfChanged(*scene.ui, *scene.lighting));
    EXPECT_EQ(renderer.lastRedrawnShare(), 1.0f) << "a framebuffer Glint has not drawn into is drawn whole";
    glDeleteFramebuffers(1, &other);
    glDeleteRenderbuffers(1, &color);
}

TEST(EmbedMisuse, RenderFromAThreadWithoutTheContextIsAnError) {
    EmbeddedScene scene = makeEmbeddedScene();
    ASSERT_TRUE(scene.renderer);
    // GL contexts are current per thread: the application's context stays current on this one.
    std::string error;
    std::thread other([&] {
        const Result<bool> drawn = scene.renderer->render(*scene.ui, *scene.lighting);
        error = drawn ? "(drawn)" : drawn.error();
    });
    other.join();
    EXPECT_NE(error.find("context"), std::string::npos) << error;
    EXPECT_TRUE(scene.renderer->render(*scene.ui, *scene.lighting)) << "the owning thread still renders";
}

TEST(EmbedBackend, RenderAfterTheAppReleasedItsContextIsAnErrorAndResizeTakesEffect) {
    EmbeddedScene scene = makeEmbeddedScene();
    ASSERT_TRUE(scene.renderer);

    EGLDisplay display = eglGetCurrentDisplay();
    ASSERT_NE(display, EGL_NO_DISPLAY);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    const Result<bool> drawn = scene.renderer->render(*scene.ui, *scene.lighting);
    EXPECT_FALSE(drawn) << "render with no current context must fail";
    if (!drawn) {
        EXPECT_NE(drawn.error().find("context"), std::string::npos) << drawn.error();
    }

    ASSERT_TRUE(scene.app.context->makeCurrent());
    ASSERT_TRUE(scene.app.external->resize({100, 50}));
    ASSERT_TRUE(scene.renderer->render(*scene.ui, *scene.lighting));
    const Rgba8Image half = scene.renderer->readPixels();
    EXPECT_EQ(half.width(), 100);
    EXPECT_EQ(half.height(), 50);
}

}  // namespace
}  // namespace glint
