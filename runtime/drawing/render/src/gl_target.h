#pragma once
// A texture with a framebuffer around it: the offscreen targets of the frame (HDR scene, backdrop copies,
// blur and bloom levels).
#include <glint/RenderBackend.h>

#include "gl/gl.h"
#include "gl_program.h"

#include <optional>
#include <vector>


namespace glint::gl {

// A rectangle of a target's pixels in window coordinates (y up), for blits and scissors.
struct WindowRect {
    int x = 0, y = 0, width = 0, height = 0;
};

class ColorTarget {
public:
    ColorTarget() = default;
    ~ColorTarget();
    ColorTarget(const ColorTarget&) = delete;
    ColorTarget& operator=(const ColorTarget&) = delete;

    // (Re)allocates as RGBA16F of `size` with linear filtering and clamped edges; true when complete.
    bool ensure(PixelSize size, bool withDepth = false);

    GLuint texture() const { return texture_; }
    GLuint framebuffer() const { return framebuffer_; }
    PixelSize size() const { return size_; }

    // Binds the framebuffer and sets the viewport to the whole target.
    void bind() const;

private:
    GLuint texture_ = 0;
    GLuint framebuffer_ = 0;
    GLuint depth_ = 0;
    PixelSize size_;
    bool hasDepth_ = false;
};

// Draws the full-screen triangle (fullscreen.vert.glsl) with the program in use into the bound target: inside
// each of `parts` (window pixels), or over all of it when there are none. Leaves the scissor test off.
void drawFullscreenInside(const std::optional<std::vector<WindowRect>>& parts);

// How every full-screen pass reads its input: `source`'s texture on unit 0 as `uSource` of `program`, which must
// be in use, and its size in texels as `uSourceSize`.
void bindPassSource(const Program& program, const ColorTarget& source);

}  // namespace glint::gl
