#pragma once
// Rendering into a GL context the application owns (its own window, toolkit or EGL setup). Glint neither creates
// nor binds the context: the application makes its OpenGL ES 3 context current before Renderer::create and before
// each Renderer::render, on the same thread, and tells the backend its framebuffer's size when it changes.
#include <glint/Export.h>
#include <glint/RenderBackend.h>

#include <memory>
#include <string>

namespace glint {

class GLINT_API ExternalContextBackend : public RenderBackend {
public:
    // The framebuffer's new size in pixels, after the application's window or target changed size.
    // The error names a size outside 1..16384; the previous size stays.
    virtual Result<bool> resize(PixelSize size) = 0;
    // Another framebuffer object of the application's to draw into from the next frame (0: the default one).
    virtual void setFramebuffer(unsigned framebuffer) = 0;
    // Whether the framebuffer still holds Glint's last frame when the next one starts: true for an object the
    // application only reads or copies from between frames. Renderer::renderIfChanged then writes only what
    // changed (RenderBackend::keepsFramebuffer). False at first, which is right for a window's default
    // framebuffer and for one the application draws into too.
    virtual void setKeepsFramebuffer(bool keeps) = 0;
};

// `framebuffer` is the application's GL framebuffer object that receives the final image (0 for the default
// framebuffer of its window). makeCurrent() creates nothing: it reports whether some GL context is current on the
// calling thread, so Renderer::create and Renderer::render fail with an error when none is. present() does nothing;
// the application swaps its own buffers. The error names a size outside 1..16384.
GLINT_API Result<std::unique_ptr<ExternalContextBackend>> createExternalContextBackend(PixelSize size, unsigned framebuffer = 0);

}  // namespace glint
