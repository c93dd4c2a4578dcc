#pragma once
// Lit surfaces as instances of one quad (surface.vert.glsl): the renderer queues the surfaces of one shading
// variant and draws them with one instanced draw, so a thousand buttons cost one state change, not a thousand.
#include "gl/gl.h"
#include "widgets/draw_list.h"

#include <vector>

namespace glint {

class SurfaceBatch {
public:
    // Creates the vertex array and instance buffer in the current context.
    SurfaceBatch();
    ~SurfaceBatch();
    SurfaceBatch(const SurfaceBatch&) = delete;
    SurfaceBatch& operator=(const SurfaceBatch&) = delete;

    void append(const LitSurface& surface);
    bool empty() const { return instances_.empty(); }

    // Draws what was appended, in order, with the surface program in use, and empties the batch. Leaves the
    // batch's vertex array bound.
    void draw();
    void clear() { instances_.clear(); }

    // Six vec4 per instance, in the attribute order of surface.vert.glsl.
    static constexpr int kFloatsPerSurface = 24;

private:
    GLuint vertexArray_ = 0;
    GLuint instanceBuffer_ = 0;
    std::vector<float> instances_;
};

}  // namespace glint
