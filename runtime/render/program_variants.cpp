#include "render/program_variants.h"

#include "widgets/material.h"

namespace glint {

ProgramVariants::ProgramVariants(std::string vertexFile, std::string fragmentFile, std::vector<std::string_view> defines)
    : vertexFile_(std::move(vertexFile)), fragmentFile_(std::move(fragmentFile)), defines_(std::move(defines)) {}

Result<const gl::Program*> ProgramVariants::get(unsigned features) {
    if (const auto found = programs_.find(features); found != programs_.end()) return &found->second;
    std::vector<std::string_view> defines;
    for (std::size_t bit = 0; bit < defines_.size(); ++bit) {
        if (features & (1u << bit)) defines.push_back(defines_[bit]);
    }
    Result<gl::Program> built = gl::buildProgram(vertexFile_, fragmentFile_, gl::embeddedShaders(), defines);
    if (!built) return Error{built.error()};
    return &programs_.emplace(features, std::move(built).value()).first->second;
}

ProgramVariants surfaceVariants() {
    return {"surface.vert.glsl", "widget.frag.glsl",
            {"GLINT_GLASS", "GLINT_ANISOTROPIC", "GLINT_BUMP_MAP", "GLINT_NORMAL_MAP", "GLINT_GLOSS_MAP", "GLINT_PARALLAX",
             "GLINT_TEXT_RELIEF"}};
}

ProgramVariants modelVariants() { return {"mesh.vert.glsl", "mesh.frag.glsl", {"GLINT_GLASS", "GLINT_ANISOTROPIC"}}; }

unsigned shadingFeatures(const Material& material) {
    if (material.transmission > 0.0f) return kSurfaceGlass;
    return material.anisotropy > 0.0f ? unsigned{kSurfaceAnisotropic} : 0u;  // glass shades no brushed highlight
}

ProgramVariants postVariants() {
    return {"fullscreen.vert.glsl", "tonemap.frag.glsl",
            {"GLINT_TONE_ACES", "GLINT_TONE_REINHARD", "GLINT_TONE_CLAMP", "GLINT_DITHER", "GLINT_BLOOM"}};
}

}  // namespace glint
