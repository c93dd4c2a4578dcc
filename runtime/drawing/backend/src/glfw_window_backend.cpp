// A GLFW window with an OpenGL ES 3.0 context, so that one shader dialect serves the window and headless paths.
#include <glint/WindowBackend.h>

#include "gl/gl.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

namespace glint {
namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

// GLFW reports typed text a code point at a time.
void appendUtf8(std::string& text, unsigned codepoint) {
    if (codepoint < 0x80) {
        text += static_cast<char>(codepoint);
    } else if (codepoint < 0x800) {
        text += static_cast<char>(0xC0 | (codepoint >> 6));
        text += static_cast<char>(0x80 | (codepoint & 0x3F));
    } else if (codepoint < 0x10000) {
        text += static_cast<char>(0xE0 | (codepoint >> 12));
        text += static_cast<char>(0x80 | ((codepoint >> 6) & 0x3F));
        text += static_cast<char>(0x80 | (codepoint & 0x3F));
    } else if (codepoint < 0x110000) {
        text += static_cast<char>(0xF0 | (codepoint >> 18));
        text += static_cast<char>(0x80 | ((codepoint >> 12) & 0x3F));
        text += static_cast<char>(0x80 | ((codepoint >> 6) & 0x3F));
        text += static_cast<char>(0x80 | (codepoint & 0x3F));
    }
}

// The system clipboard through GLFW (the X11 selection or Wayland's data device); empty when it holds no text.
// GLFW 3.3 takes no window for it (the argument is deprecated), so one outliving the window dangles nothing: after
// glfwTerminate it reads empty and writes nowhere.
class GlfwClipboard final : public Clipboard {
public:
    std::string text() const override {
        const char* text = glfwGetClipboardString(nullptr);
        return text ? text : "";
    }
    void setText(std::string_view utf8) override { glfwSetClipboardString(nullptr, std::string(utf8).c_str()); }
};

// The renderer draws into an offscreen RGBA8 framebuffer that present() copies to the window and swaps: a
// window's back buffer is undefined after a swap, and the copy lets the renderer draw only what changed into a
// frame that kept the last one (RenderBackend::keepsFramebuffer).
class GlfwWindowBackend final : public WindowBackend {
public:
    ~GlfwWindowBackend() override {
        if (window_ != nullptr) {
            glfwMakeContextCurrent(window_);
            glDeleteFramebuffers(1, &frameFramebuffer_);
            glDeleteRenderbuffers(1, &frameColor_);
            glfwDestroyWindow(window_);
        }
        glfwTerminate();
    }

    Result<void> initialise(PixelSize size, const std::string& title) {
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
        glfwSetWindowUserPointer(window_, this);
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { self(w).cursorMoved(x, y); });
        glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
            self(w).buttonChanged(button, action);
        });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
            GlfwWindowBackend& window = self(w);
            window.input_.events.emplace_back(WheelEvent{window.lastX_, window.lastY_,
                                                         static_cast<float>(dx) * kWheelPixelsPerStep,
                                                         static_cast<float>(dy) * kWheelPixelsPerStep});
        });
        glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int entered) {
            if (!entered) self(w).input_.events.emplace_back(PointerEvent{PointerEvent::Type::Leave, 0.0f, 0.0f});
        });
        glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { self(w).input_.exposed = true; });
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
            if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
            if (std::optional<Key> mapped = mapKey(key)) {
                self(w).input_.events.emplace_back(KeyEvent{*mapped, modifiersOf(mods)});
            }
        });
        glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned codepoint) {
            auto& events = self(w).input_.events;
            if (events.empty() || !std::holds_alternative<std::string>(events.back())) events.emplace_back(std::string());
            appendUtf8(std::get<std::string>(events.back()), codepoint);
        });
        clipboard_ = std::make_shared<GlfwClipboard>();
        const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        description_ = std::string("GLFW window (") + (renderer ? renderer : "unknown renderer") + ")";
        return {};
    }

    std::string description() const override { return description_; }
    bool makeCurrent() override {
        glfwMakeContextCurrent(window_);
        return true;
    }
    // The offscreen frame at the window's current size, allocated anew when the size changed (the renderer
    // then draws the whole frame: its size is part of what it compares).
    unsigned framebuffer() const override {
        const PixelSize size = framebufferSize();
        if (frameFramebuffer_ != 0 && size == frameSize_) return frameFramebuffer_;
        if (frameFramebuffer_ == 0) {
            glGenFramebuffers(1, &frameFramebuffer_);
            glGenRenderbuffers(1, &frameColor_);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, frameColor_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, std::max(size.width, 1), std::max(size.height, 1));
        glBindFramebuffer(GL_FRAMEBUFFER, frameFramebuffer_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, frameColor_);
        frameSize_ = size;
        return frameFramebuffer_;
    }
    PixelSize framebufferSize() const override {
        PixelSize size;
        glfwGetFramebufferSize(window_, &size.width, &size.height);
        return size;
    }
    float devicePixelRatio() const override {
        int windowWidth = 1, windowHeight = 1;
        glfwGetWindowSize(window_, &windowWidth, &windowHeight);
        return static_cast<float>(framebufferSize().width) / static_cast<float>(std::max(windowWidth, 1));
    }
    void present() override {
        if (frameFramebuffer_ != 0) {
            glBindFramebuffer(GL_READ_FRAMEBUFFER, frameFramebuffer_);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
            glBlitFramebuffer(0, 0, frameSize_.width, frameSize_.height, 0, 0, frameSize_.width, frameSize_.height,
                              GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
        }
        glfwSwapBuffers(window_);
    }
    bool keepsFramebuffer() const override { return true; }
    bool pollEvents(double waitSeconds) override {
        input_ = WindowInput{};
        if (waitSeconds > 0.0) glfwWaitEventsTimeout(waitSeconds);
        else glfwPollEvents();
        return !glfwWindowShouldClose(window_);
    }
    const WindowInput& input() const override { return input_; }
    void setTitle(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }
    std::shared_ptr<Clipboard> clipboard() override { return clipboard_; }

private:
    static GlfwWindowBackend& self(GLFWwindow* window) {
        return *static_cast<GlfwWindowBackend*>(glfwGetWindowUserPointer(window));
    }

    // GLFW names keys by their place on a US layout; so does Key.
    static std::optional<Key> mapKey(int key) {
        if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return static_cast<Key>(static_cast<int>(Key::A) + key - GLFW_KEY_A);
        switch (key) {
            case GLFW_KEY_TAB: return Key::Tab;
            case GLFW_KEY_ENTER:
            case GLFW_KEY_KP_ENTER: return Key::Enter;
            case GLFW_KEY_SPACE: return Key::Space;
            case GLFW_KEY_ESCAPE: return Key::Escape;
            case GLFW_KEY_BACKSPACE: return Key::Backspace;
            case GLFW_KEY_DELETE: return Key::Delete;
            case GLFW_KEY_LEFT: return Key::Left;
            case GLFW_KEY_RIGHT: return Key::Right;
            case GLFW_KEY_UP: return Key::Up;
            case GLFW_KEY_DOWN: return Key::Down;
            case GLFW_KEY_HOME: return Key::Home;
            case GLFW_KEY_END: return Key::End;
            case GLFW_KEY_PAGE_UP: return Key::PageUp;
            case GLFW_KEY_PAGE_DOWN: return Key::PageDown;
            default: return std::nullopt;
        }
    }

    static KeyModifiers modifiersOf(int mods) {
        KeyModifiers held = KeyModifiers::None;
        if (mods & GLFW_MOD_SHIFT) held = held | KeyModifiers::Shift;
        if (mods & GLFW_MOD_CONTROL) held = held | KeyModifiers::Control;
        if (mods & GLFW_MOD_ALT) held = held | KeyModifiers::Alt;
        if (mods & GLFW_MOD_SUPER) held = held | KeyModifiers::Super;
        return held;
    }

    // Window coordinates to framebuffer pixels, the space the UI is laid out in.
    std::pair<float, float> toPixels(double x, double y) const {
        int windowWidth = 1, windowHeight = 1, pixelWidth = 1, pixelHeight = 1;
        glfwGetWindowSize(window_, &windowWidth, &windowHeight);
        glfwGetFramebufferSize(window_, &pixelWidth, &pixelHeight);
        return {static_cast<float>(x * pixelWidth / std::max(windowWidth, 1)),
                static_cast<float>(y * pixelHeight / std::max(windowHeight, 1))};
    }

    void cursorMoved(double x, double y) {
        const auto [px, py] = toPixels(x, y);
        if (orbiting_) {
            input_.orbitDx += px - lastX_;
            input_.orbitDy += py - lastY_;
        }
        lastX_ = px;
        lastY_ = py;
        input_.events.emplace_back(PointerEvent{PointerEvent::Type::Move, px, py});
    }

    void buttonChanged(int button, int action) {
        if (button == GLFW_MOUSE_BUTTON_RIGHT) {
            orbiting_ = action == GLFW_PRESS;
        } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
            input_.events.emplace_back(
                PointerEvent{action == GLFW_PRESS ? PointerEvent::Type::Press : PointerEvent::Type::Release, lastX_, lastY_});
        }
    }

    GLFWwindow* window_ = nullptr;
    mutable GLuint frameFramebuffer_ = 0, frameColor_ = 0;  // the offscreen frame, see framebuffer()
    mutable PixelSize frameSize_;
    WindowInput input_;
    std::shared_ptr<Clipboard> clipboard_;
    bool orbiting_ = false;
    float lastX_ = 0.0f, lastY_ = 0.0f;
    std::string description_;
};

}  // namespace

Result<std::unique_ptr<WindowBackend>> createWindowBackend(PixelSize size, const std::string& title) {
    auto backend = std::make_unique<GlfwWindowBackend>();
    if (Result<void> opened = backend->initialise(size, title); !opened) {
        return Error{"cannot open a window", opened.failure()};
    }
    return std::unique_ptr<WindowBackend>(std::move(backend));
}

}  // namespace glint
