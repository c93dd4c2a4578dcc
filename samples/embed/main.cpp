// An application with its own GL context and event loop that draws a Glint UI into its frame.
//   glint_embed UI.xml                     a GLFW window with an OpenGL ES 3.0 context, mouse forwarded to the UI
//   glint_embed UI.xml --headless OUT.png  one frame into an offscreen framebuffer, written as a PNG
// The UI is expected to declare the number player.volume and name on-click="play" (samples/embed/player.xml and
// samples/showcase do); it may import the meters plugin (samples/plugins/meters) for <level-meter>.
#include <glint/ExternalContextBackend.h>
#include <glint/ImageFile.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>
#include <glint/Version.h>

#define GLFW_INCLUDE_ES3
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <variant>

namespace {

struct App {
    std::unique_ptr<glint::Ui> ui;
    std::unique_ptr<glint::Lighting> lighting;
    int playClicks = 0;
};

int fail(const std::string& message) {
    std::fprintf(stderr, "glint_embed: %s\n", message.c_str());
    return 1;
}

// Loads the UI and wires the application's side of it: a handler and a data value. The <level-meter> comes from the
// meters plugin the markup imports, found beside the UI file, in GLINT_PLUGIN_PATH or in Glint's lib/glint/plugins;
// the plugin's preview sample data is for glint's commands, not for an application.
int loadUi(App& app, const char* path) {
    glint::UiLoadResult loaded = glint::Ui::loadFile(path);
    for (const glint::Diagnostic& diagnostic : loaded.diagnostics) {
        std::fputs(glint::formatDiagnostic(diagnostic).c_str(), stderr);
    }
    if (!loaded.ui) return fail(std::string("cannot load ") + path);
    app.ui = std::move(loaded.ui);
    app.ui->registerHandler("play", [&app](const glint::UiEvent& event) {
        ++app.playClicks;
        std::printf("%s on '%s' (%d)\n", event.name.c_str(), event.widgetId.c_str(), app.playClicks);
    });
    app.ui->observeData("player.volume", [](const glint::UiDataValue& value) {
        if (const double* volume = std::get_if<double>(&value)) std::printf("volume %.2f\n", *volume);
    });
    if (glint::Result<bool> set = app.ui->setData("player.volume", 0.35); !set) return fail(set.error());

    glint::Result<std::unique_ptr<glint::Lighting>> lighting = glint::Lighting::Builder::from(app.ui->lighting()).build();
    if (!lighting) return fail(lighting.error());
    app.lighting = std::move(lighting).value();
    return 0;
}

// --headless: Glint's headless backend stands in for the application's own EGL setup (it makes a surfaceless
// context current and owns an RGBA8 framebuffer object); the frame is drawn through the external-context backend.
int runHeadless(App& app, const char* outputPath) {
    const glint::PixelSize size = app.ui->declaredSize();
    glint::Result<std::unique_ptr<glint::RenderBackend>> context = glint::createHeadlessBackend(size);
    if (!context) return fail(context.error());
    if (!context.value()->makeCurrent()) return fail("cannot make the headless context current");
    auto backend = glint::createExternalContextBackend(size, context.value()->framebuffer());
    if (!backend) return fail(backend.error());
    auto renderer = glint::Renderer::create(*backend.value());
    if (!renderer) return fail(renderer.error());

    // A click on the play button and a drag along the level meter from a quarter to three quarters, sent as a
    // user's pointer would send them (the window's mouse callbacks forward the same events).
    if (glint::Result<bool> clicked = app.ui->click("play"); !clicked) return fail(clicked.error());
    if (app.playClicks != 1) return fail("the click on 'play' did not reach the registered handler");
    if (glint::Result<bool> dragged = app.ui->drag("level", {0.25f, 0.5f}, {0.75f, 0.5f}); !dragged) {
        return fail(dragged.error());
    }
    const glint::Result<glint::UiDataValue> volume = app.ui->data("player.volume");
    if (!volume || std::abs(std::get<double>(volume.value()) - 0.75) > 0.02) {
        return fail("dragging the level meter to three quarters did not set player.volume to 0.75");
    }
    app.ui->update(1.0);

    if (glint::Result<bool> drawn = renderer.value()->render(*app.ui, *app.lighting); !drawn) {
        return fail(drawn.error());
    }
    const glint::Rgba8Image image = renderer.value()->readPixels();
    if (glint::Result<bool> written = glint::writePng(image, outputPath); !written) return fail(written.error());
    std::printf("wrote %s (%dx%d) with %s\n", outputPath, image.width(), image.height(),
                backend.value()->description().c_str());
    return 0;
}

void forwardCursor(GLFWwindow* window, double x, double y, glint::PointerEvent::Type type) {
    App& app = *static_cast<App*>(glfwGetWindowUserPointer(window));
    // GLFW reports screen coordinates; the UI is laid out in framebuffer pixels (they differ on HiDPI screens).
    int windowWidth = 0, windowHeight = 0, framebufferWidth = 0, framebufferHeight = 0;
    glfwGetWindowSize(window, &windowWidth, &windowHeight);
    glfwGetFramebufferSize(window, &framebufferWidth, &framebufferHeight);
    const double scaleX = windowWidth > 0 ? double(framebufferWidth) / windowWidth : 1.0;
    const double scaleY = windowHeight > 0 ? double(framebufferHeight) / windowHeight : 1.0;
    app.ui->handlePointer({type, static_cast<float>(x * scaleX), static_cast<float>(y * scaleY)});
}

int drawLoop(App& app, GLFWwindow* window) {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    auto backend = glint::createExternalContextBackend({width, height});
    if (!backend) return fail(backend.error());
    auto renderer = glint::Renderer::create(*backend.value());
    if (!renderer) return fail(renderer.error());
    double previous = glfwGetTime();
    while (!glfwWindowShouldClose(window)) {
        glfwPollEvents();
        glfwGetFramebufferSize(window, &width, &height);
        if (width > 0 && height > 0) backend.value()->resize({width, height});
        const double now = glfwGetTime();
        app.ui->update(now - previous);
        previous = now;
        // The application's own drawing would go here. Glint draws the whole framebuffer and changes GL state
        // (program, blending, bound textures, vertex array, framebuffer), so set what you need again after render().
        // An application that shows only Glint's frame calls renderIfChanged() instead and swaps when it drew.
        if (glint::Result<bool> drawn = renderer.value()->render(*app.ui, *app.lighting); !drawn) {
            return fail(drawn.error());
        }
        glfwSwapBuffers(window);
    }
    return 0;
}

int runWindow(App& app) {
    if (!glfwInit()) return fail("cannot start GLFW (no display?)");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    const glint::PixelSize declared = app.ui->declaredSize();
    GLFWwindow* window = glfwCreateWindow(declared.width, declared.height, "Glint embedded", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return fail("cannot open an OpenGL ES 3.0 window");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window, &app);
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        forwardCursor(w, x, y, glint::PointerEvent::Type::Move);
    });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
        if (button != GLFW_MOUSE_BUTTON_LEFT) return;
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        forwardCursor(w, x, y, action == GLFW_PRESS ? glint::PointerEvent::Type::Press
                                                    : glint::PointerEvent::Type::Release);
    });
    glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int entered) {
        if (!entered) forwardCursor(w, 0, 0, glint::PointerEvent::Type::Leave);
    });

    const int status = drawLoop(app, window);  // its renderer's GL objects go while the context is current
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2 && !(argc == 4 && std::strcmp(argv[2], "--headless") == 0)) {
        std::fprintf(stderr, "usage: glint_embed UI.xml [--headless OUT.png]   (Glint %s)\n", GLINT_VERSION_STRING);
        return 2;
    }
    // With libglint.so the library may be another release than the headers: its ABI changes at each 0.x minor.
    if (std::strcmp(glint::libraryVersion(), GLINT_VERSION_STRING) != 0) {
        return fail(std::string("built against Glint ") + GLINT_VERSION_STRING + " but running with " +
                    glint::libraryVersion());
    }
    App app;
    if (int status = loadUi(app, argv[1]); status != 0) return status;
    return argc == 4 ? runHeadless(app, argv[3]) : runWindow(app);
}
