// Headless rendering on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): a GLES 3 context with no
// window system, drawing into an RGBA8 framebuffer object. On a machine without a GPU Mesa selects llvmpipe.
#include <glint/RenderBackend.h>

#include "gl/gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <string>

namespace glint {
namespace {

std::string eglErrorText(const char* call) {
    return std::string(call) + " failed (EGL error 0x" + [] {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%04x", static_cast<unsigned>(eglGetError()));
        return std::string(buffer);
    }() + ")";
}

bool hasExtension(const char* extensions, const char* name) {
    if (extensions == nullptr) return false;
    const std::size_t length = std::strlen(name);
    for (const char* at = std::strstr(extensions, name); at != nullptr; at = std::strstr(at + 1, name)) {
        const bool startsWord = at == extensions || at[-1] == ' ';
        const bool endsWord = at[length] == '\0' || at[length] == ' ';
        if (startsWord && endsWord) return true;
    }
    return false;
}

// Every backend gets the same surfaceless display, and EGL does not count eglInitialize: one backend's
// eglTerminate would destroy the contexts of all the others. The last backend using the display terminates it.
std::mutex displayMutex;
int displayUsers = 0;

void useDisplay() {
    const std::lock_guard lock(displayMutex);
    ++displayUsers;
}

void releaseDisplay(EGLDisplay display) {
    const std::lock_guard lock(displayMutex);
    if (--displayUsers == 0) eglTerminate(display);
}

class HeadlessEglBackend final : public RenderBackend {
public:
    ~HeadlessEglBackend() override {
        if (display_ == EGL_NO_DISPLAY) return;
        if (context_ != EGL_NO_CONTEXT && eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            glDeleteFramebuffers(1, &framebuffer_);
            glDeleteRenderbuffers(1, &colorBuffer_);
        }
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        releaseDisplay(display_);
    }

    Result<void> initialise(PixelSize size, float devicePixelRatio) {
        if (size.width <= 0 || size.height <= 0 || size.width > 16384 || size.height > 16384) {
            return Error{"headless framebuffer size " + std::to_string(size.width) + "x" +
                         std::to_string(size.height) + " is outside 1..16384"};
        }
        if (!(devicePixelRatio > 0.0f) || !std::isfinite(devicePixelRatio)) {
            return Error{"headless device pixel ratio " + std::to_string(devicePixelRatio) + " is not above 0"};
        }
        size_ = size;
        devicePixelRatio_ = devicePixelRatio;
        const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
            return Error{"EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); install the Debian "
                         "package 'libegl-mesa0'"};
        }
        auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (getPlatformDisplay == nullptr) return Error{"eglGetPlatformDisplayEXT is not available"};
        display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display_ == EGL_NO_DISPLAY) return Error{eglErrorText("eglGetPlatformDisplayEXT")};
        if (!eglInitialize(display_, nullptr, nullptr)) {
            display_ = EGL_NO_DISPLAY;
            return Error{eglErrorText("eglInitialize")};
        }
        useDisplay();
        if (!hasExtension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
            return Error{"the EGL display cannot make a context current without a surface"};
        }
        if (!eglBindAPI(EGL_OPENGL_ES_API)) return Error{eglErrorText("eglBindAPI")};

        const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configCount = 0;
        if (!eglChooseConfig(display_, configAttributes, &config, 1, &configCount) || configCount == 0) {
            return Error{"no EGL configuration supports OpenGL ES 3 without a surface"};
        }
        const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttributes);
        if (context_ == EGL_NO_CONTEXT) return Error{eglErrorText("eglCreateContext (OpenGL ES 3.0)")};
        if (!makeCurrent()) return Error{eglErrorText("eglMakeCurrent")};

        glGenRenderbuffers(1, &colorBuffer_);
        glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.width, size.height);
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer_);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            return Error{"the headless RGBA8 framebuffer is incomplete"};
        }
        const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        description_ = std::string("headless EGL (") + (renderer ? renderer : "unknown renderer") + ")";
        return {};
    }

    std::string description() const override { return description_; }
    bool makeCurrent() override {
        return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
    }
    unsigned framebuffer() const override { return framebuffer_; }
    PixelSize framebufferSize() const override { return size_; }
    float devicePixelRatio() const override { return devicePixelRatio_; }
    void present() override { glFinish(); }
    bool keepsFramebuffer() const override { return true; }

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GLuint framebuffer_ = 0;
    GLuint colorBuffer_ = 0;
    PixelSize size_;
    float devicePixelRatio_ = 1.0f;
    std::string description_;
};

}  // namespace

Result<std::unique_ptr<RenderBackend>> createHeadlessBackend(PixelSize size, float devicePixelRatio) {
    auto backend = std::make_unique<HeadlessEglBackend>();
    if (Result<void> started = backend->initialise(size, devicePixelRatio); !started) {
        return Error{"cannot start headless rendering", started.failure()};
    }
    return std::unique_ptr<RenderBackend>(std::move(backend));
}

}  // namespace glint
