#pragma once
// A desktop window (GLFW) with an OpenGL ES 3 context, for the viewer and for apps that let Glint own the window.
#include <glint/Clipboard.h>
#include <glint/Export.h>
#include <glint/Input.h>
#include <glint/RenderBackend.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace glint {

// Pixels of content motion per notch of a mouse wheel (GLFW reports notches; trackpads report fractions of one).
inline constexpr float kWheelPixelsPerStep = 48.0f;

// What happened in the window since the last pollEvents: pointer events in window pixels (the framebuffer's when
// they differ, as on HiDPI screens), keys, text, and the drag of the secondary button that turns the device.
// One thing the user did: a pointer event, a wheel turn (at the pointer, kWheelPixelsPerStep per notch), the press
// or a repeat of a held key (for Ui::handleKey), or text typed (UTF-8, for Ui::handleText).
using WindowEvent = std::variant<PointerEvent, WheelEvent, KeyEvent, std::string>;

struct WindowInput {
    // In the order they came, whatever their kind: a key's press comes before the text it types, and text typed
    // before a click lands in the field that had the focus before the click moved it.
    std::vector<WindowEvent> events;
    float orbitDx = 0.0f;  // pixels dragged with the right button held
    float orbitDy = 0.0f;
    bool exposed = false;  // the window system lost the window's content (uncovered, restored): draw again
};

class GLINT_API WindowBackend : public RenderBackend {
public:
    // Processes pending window events, first waiting up to `waitSeconds` for one when none is pending (0: no
    // wait; a loop with nothing to draw waits instead of spinning). Returns false once the user has asked to
    // close the window.
    virtual bool pollEvents(double waitSeconds) = 0;
    // The input gathered by the last pollEvents.
    virtual const WindowInput& input() const = 0;
    virtual void setTitle(const std::string& title) = 0;
    // The system clipboard, for Ui::setClipboard; it reaches the system only while this backend lives.
    virtual std::shared_ptr<Clipboard> clipboard() = 0;
};

// Fails with a message when no display is available (for example, no DISPLAY or WAYLAND_DISPLAY).
GLINT_API Result<std::unique_ptr<WindowBackend>> createWindowBackend(PixelSize size, const std::string& title);

}  // namespace glint
