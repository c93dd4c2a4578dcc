// A backend over a GL context the application owns: no EGL, no GLFW. Whether a context is current is asked of GL
// itself, since eglGetCurrentContext or glfwGetCurrentContext would tie the backend to one platform: with no
// current context, libglvnd's dispatch (and every GLES driver Glint runs on) answers glGetString with null.
#include <glint/ExternalContextBackend.h>

#include "gl/gl.h"

#include <string>

namespace glint {
namespace {

Result<void> checkSize(PixelSize size) {
    if (size.width <= 0 || size.height <= 0 || size.width > 16384 || size.height > 16384) {
        return Error{"external framebuffer size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                     " is outside 1..16384"};
    }
    return {};
}

class ExternalContext final : public ExternalContextBackend {
public:
    ExternalContext(PixelSize size, unsigned framebuffer) : size_(size), framebuffer_(framebuffer) {}

    // Asked of GL each time: the application makes its context current when it likes, not only through us.
    std::string description() const override {
        if (glGetString(GL_VERSION) == nullptr) return "external GL context (none is current on this thread)";
        const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        return "external GL context (" + std::string(renderer ? renderer : "unknown renderer") + ")";
    }
    bool makeCurrent() override { return glGetString(GL_VERSION) != nullptr; }
    std::string makeCurrentError() const override {
        return "no GL context is current on this thread: the external context backend draws with the application's "
               "context, so make it current before Renderer::create and every render";
    }
    unsigned framebuffer() const override { return framebuffer_; }
    PixelSize framebufferSize() const override { return size_; }
    void present() override {}

    Result<bool> resize(PixelSize size) override {
        if (Result<void> valid = checkSize(size); !valid) return valid.failure();
        size_ = size;
        return true;
    }
    void setFramebuffer(unsigned framebuffer) override { framebuffer_ = framebuffer; }
    void setKeepsFramebuffer(bool keeps) override { keeps_ = keeps; }
    bool keepsFramebuffer() const override { return keeps_; }

private:
    PixelSize size_;
    unsigned framebuffer_ = 0;
    bool keeps_ = false;
};

}  // namespace

Result<std::unique_ptr<ExternalContextBackend>> createExternalContextBackend(PixelSize size, unsigned framebuffer) {
    if (Result<void> valid = checkSize(size); !valid) return valid.failure();
    return std::unique_ptr<ExternalContextBackend>(std::make_unique<ExternalContext>(size, framebuffer));
}

}  // namespace glint
