#pragma once
// The contract between Glint's renderer and a platform: a current OpenGL ES 3 context and a framebuffer that
// receives the final 8-bit image. A new platform implements these five calls (and a sixth, when its framebuffer
// keeps its pixels between frames); the renderer includes no platform header. Backends here: headless EGL (tests, `glint snap`), a GLFW window (`glint view`) and a context
// the application owns (ExternalContextBackend.h).
#include <glint/Export.h>
#include <glint/Result.h>

#include <memory>
#include <string>

namespace glint {

struct PixelSize {
    int width = 0;
    int height = 0;
    bool operator==(const PixelSize&) const = default;
};

class GLINT_API RenderBackend {
public:
    virtual ~RenderBackend() = default;

    // A short name for logs and test reports, including the GL renderer string ("headless EGL (llvmpipe)").
    virtual std::string description() const = 0;
    // Makes the backend's context current on the calling thread.
    virtual bool makeCurrent() = 0;
    // What the renderer reports when makeCurrent() fails: a backend that knows why says so.
    virtual std::string makeCurrentError() const { return "cannot make the " + description() + " context current"; }
    // The GL framebuffer object that receives the final image (0 for a window's default framebuffer).
    virtual unsigned framebuffer() const = 0;
    virtual PixelSize framebufferSize() const = 0;
    // Framebuffer pixels per point of the display (2 on a HiDPI screen): how large a UI unit is drawn under the
    // default scale policy (Ui.h, ScalePolicy::Device).
    virtual float devicePixelRatio() const { return 1.0f; }
    // Shows the finished frame: swaps a window's buffers; nothing for an offscreen target.
    virtual void present() = 0;
    // True when the framebuffer still holds the last frame the renderer drew when the next one starts (an
    // offscreen target nothing else draws into). Renderer::renderIfChanged then draws only the part of the
    // final image that changed; otherwise (a window's buffers after a swap are undefined) the whole of it.
    virtual bool keepsFramebuffer() const { return false; }
};

// An offscreen RGBA8 framebuffer on Mesa's surfaceless EGL platform: no display, no GPU needed (llvmpipe). It
// keeps the renderer's last frame (keepsFramebuffer), so draw into it only through the renderer. `devicePixelRatio`
// is the display it stands in for (`glint snap --scale`).
GLINT_API Result<std::unique_ptr<RenderBackend>> createHeadlessBackend(PixelSize size, float devicePixelRatio = 1.0f);

}  // namespace glint
