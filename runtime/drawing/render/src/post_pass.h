#pragma once
// The last pass of a frame (tonemap.frag.glsl): the HDR scene, the UI's background under it and its glow, through
// exposure, the tone map, sRGB encoding and the dither, into the backend's 8-bit framebuffer.
#include <glint/Result.h>
#include <glint/Ui.h>

#include "gl_target.h"
#include "program_variants.h"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace glint {

class PostPass {
public:
    // Compiles the variant every UI starts with, so that a tonemap shader that does not compile is an error here.
    Result<bool> prepare();

    // What a frame's post pass reads: the scene (premultiplied, alpha = coverage of the widgets) and the glow
    // (0 without bloom), and the UI's settings that choose the variant and its uniforms.
    struct Inputs {
        GLuint scene = 0;
        GLuint glow = 0;
        PixelSize size;
        glm::vec3 background{0.0f};  // linear
        const DisplayDeclaration* display = nullptr;
        const LightingDeclaration* lighting = nullptr;
    };
    // Draws into `framebuffer`, inside each of `parts` (window pixels; they must not overlap) or over all of it.
    // Leaves units 0 and 1 bound to the inputs.
    Result<bool> draw(GLuint framebuffer, const Inputs& inputs, const std::optional<std::vector<gl::WindowRect>>& parts);

private:
    ProgramVariants programs_ = postVariants();
};

}  // namespace glint
