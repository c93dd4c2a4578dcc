#pragma once
// A desktop window (GLFW) with an OpenGL ES 3 context, for the viewer and for apps that let Glint own the window.
#include <glint/RenderBackend.h>

namespace glint {

class WindowBackend : public RenderBackend {
public:
    // Processes pending window events; returns false once the user has asked to close the window.
    virtual bool pollEvents() = 0;
};

// Fails with a message when no display is available (for example, no DISPLAY or WAYLAND_DISPLAY).
Result<std::unique_ptr<WindowBackend>> createWindowBackend(PixelSize size, const std::string& title);

}  // namespace glint
