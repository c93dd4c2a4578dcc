#pragma once
// The variants of the lit surface program (surface.vert.glsl + widget.frag.glsl) and of the model program
// (mesh.vert.glsl + mesh.frag.glsl). Each optional shading feature is compiled in or left out by a define rather
// than switched by a uniform: a software rasteriser such as llvmpipe runs both sides of every branch, so a feature
// behind a flag cost every pixel of every surface its texture reads (measured on the showcase at 1280x720 with
// one llvmpipe thread: 74 ms of surfaces with flags, 17 ms as variants). GPUs gain registers from it too.
#include "render/gl_program.h"

#include <glint/Result.h>

#include <unordered_map>

namespace glint {

struct Material;

// Bits of a surface variant.
enum SurfaceFeature : unsigned {
    kSurfaceGlass = 1u << 0,
    kSurfaceAnisotropic = 1u << 1,  // brushed metal's stretched highlight
    kSurfaceBumpMap = 1u << 2,
    kSurfaceNormalMap = 1u << 3,
    kSurfaceGlossMap = 1u << 4,
    kSurfaceParallax = 1u << 5,  // only with a bump map
    kSurfaceTextRelief = 1u << 6,
};

// The features a material's shading needs, detail maps aside (those depend on which maps could be read).
unsigned shadingFeatures(const Material& material);

class SurfacePrograms {
public:
    // Compiles the variants every UI draws with (plain, brushed and glass surfaces, plain and brushed models), so
    // that a shader that does not compile is an error when the renderer is created.
    static Result<SurfacePrograms> create();

    // The surface program with exactly `features`, compiled on first use.
    Result<const gl::Program*> surface(unsigned features);
    // The model program; models use only kSurfaceAnisotropic.
    const gl::Program& model(unsigned features) const;

private:
    std::unordered_map<unsigned, gl::Program> surfaces_;
    gl::Program plainModel_, brushedModel_;
};

}  // namespace glint
