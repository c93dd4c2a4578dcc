// A GLFW window with an OpenGL ES 3.0 context, so that one shader dialect serves the window and headless paths.
#include <glint/WindowBackend.h>

#include "render/gl.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

namespace glint {
namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

class GlfwWindowBackend final : public WindowBackend {
public:
    ~GlfwWindowBackend() override {
        if (window_ != nullptr) glfwDestroyWindow(window_);
        glfwTerminate();
    }

    Result<bool> initialise(PixelSize size, const std::string& title) {
        if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
            return Error{"no display (neither DISPLAY nor WAYLAND_DISPLAY is set)"};
        }
        if (!glfwInit()) return Error{"glfwInit failed: " + lastGlfwError()};
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
        window_ = glfwCreateWindow(size.width, size.height, title.c_str(), nullptr, nullptr);
        if (window_ == nullptr) return Error{"cannot open an OpenGL ES 3.0 window: " + lastGlfwError()};
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(1);
        const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        description_ = std::string("GLFW window (") + (renderer ? renderer : "unknown renderer") + ")";
        return true;
    }

    std::string description() const override { return description_; }
    bool makeCurrent() override {
        glfwMakeContextCurrent(window_);
        return true;
    }
    unsigned framebuffer() const override { return 0; }
    PixelSize framebufferSize() const override {
        PixelSize size;
        glfwGetFramebufferSize(window_, &size.width, &size.height);
        return size;
    }
    void present() override { glfwSwapBuffers(window_); }
    bool pollEvents() override {
        glfwPollEvents();
        return !glfwWindowShouldClose(window_);
    }

private:
    GLFWwindow* window_ = nullptr;
    std::string description_;
};

}  // namespace

Result<std::unique_ptr<WindowBackend>> createWindowBackend(PixelSize size, const std::string& title) {
    auto backend = std::make_unique<GlfwWindowBackend>();
    if (Result<bool> opened = backend->initialise(size, title); !opened) {
        return Error{"cannot open a window: " + opened.error()};
    }
    return std::unique_ptr<WindowBackend>(std::move(backend));
}

}  // namespace glint
