#pragma once
// Programs whose optional features are compiled in or left out by defines rather than switched by uniforms: a
// software rasteriser such as llvmpipe runs both sides of every branch, so a feature behind a flag costs every
// pixel its work whether it is on or not (measured on the showcase at 1280x720 with one llvmpipe thread: the lit
// surfaces took 74 ms with flags and 17 ms as variants). GPUs gain registers from it too.
#include "gl_program.h"

#include <glint/Result.h>

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace glint {

struct Material;

// A feature bit and the define that compiles it in.
struct FeatureDefine {
    unsigned feature;
    std::string_view define;
};

// One vertex + fragment pair and the optional features its shaders know.
class ProgramVariants {
public:
    ProgramVariants(std::string vertexFile, std::string fragmentFile, std::vector<FeatureDefine> defines);

    // The variant with the known ones of `features`, compiled on first use; bits the shaders do not know are
    // ignored, so callers can pass a material's whole feature set.
    Result<const gl::Program*> get(unsigned features);

private:
    std::string vertexFile_, fragmentFile_;
    std::vector<FeatureDefine> defines_;
    unsigned known_ = 0;
    std::unordered_map<unsigned, gl::Program> programs_;
};

// The features of the lit surface program (surface.vert.glsl + widget.frag.glsl) and of the model program
// (mesh.vert.glsl + mesh.frag.glsl, which knows only kSurfaceAnisotropic).
enum SurfaceFeature : unsigned {
    kSurfaceGlass = 1u << 0,
    kSurfaceAnisotropic = 1u << 1,  // brushed metal's stretched highlight
    kSurfaceBumpMap = 1u << 2,
    kSurfaceNormalMap = 1u << 3,
    kSurfaceGlossMap = 1u << 4,
    kSurfaceParallax = 1u << 5,  // only with a bump map
    kSurfaceTextRelief = 1u << 6,
    kSurfaceLens = 1u << 7,        // glass with thickness: liquid glass's lens (glass_lens.glsl)
    kSurfaceDispersion = 1u << 8,  // a lens's colours read apart, one backdrop read each
    kSurfaceGlassGroup = 1u << 9,  // a glass group's merged shape (glass_group.glsl), not the instance's rectangle
    kSurfaceVeil = 1u << 10,       // a glass variant's tint layer and veil (glass_veil.glsl)
};
ProgramVariants surfaceVariants();
ProgramVariants modelVariants();

// The features a material's shading needs, detail maps aside (those depend on which maps could be read).
unsigned shadingFeatures(const Material& material);

// The features of the post pass (fullscreen.vert.glsl + tonemap.frag.glsl); no tone-map bit is the highlight
// shoulder.
enum PostFeature : unsigned {
    kPostAces = 1u << 0,
    kPostReinhard = 1u << 1,
    kPostClamp = 1u << 2,
    kPostDither = 1u << 3,
    kPostBloom = 1u << 4,
};
ProgramVariants postVariants();

}  // namespace glint
