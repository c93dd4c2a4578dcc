#include "program_variants.h"

#include "widgets/material.h"

namespace glint {

ProgramVariants::ProgramVariants(std::string vertexFile, std::string fragmentFile, std::vector<FeatureDefine> defines)
    : vertexFile_(std::move(vertexFile)), fragmentFile_(std::move(fragmentFile)), defines_(std::move(defines)) {
    for (const FeatureDefine& entry : defines_) known_ |= entry.feature;
}

Result<const gl::Program*> ProgramVariants::get(unsigned features) {
    features &= known_;
    if (const auto found = programs_.find(features); found != programs_.end()) return &found->second;
    std::vector<std::string_view> defines;
    for (const FeatureDefine& entry : defines_) {
        if (features & entry.feature) defines.push_back(entry.define);
    }
    Result<gl::Program> built = gl::buildProgram(vertexFile_, fragmentFile_, gl::embeddedShaders(), defines);
    if (!built) return Error{built.error()};
    return &programs_.emplace(features, std::move(built).value()).first->second;
}

ProgramVariants surfaceVariants() {
    return {"surface.vert.glsl",
            "widget.frag.glsl",
            {{kSurfaceGlass, "GLINT_GLASS"},
             {kSurfaceAnisotropic, "GLINT_ANISOTROPIC"},
             {kSurfaceBumpMap, "GLINT_BUMP_MAP"},
             {kSurfaceNormalMap, "GLINT_NORMAL_MAP"},
             {kSurfaceGlossMap, "GLINT_GLOSS_MAP"},
             {kSurfaceParallax, "GLINT_PARALLAX"},
             {kSurfaceTextRelief, "GLINT_TEXT_RELIEF"},
             {kSurfaceLens, "GLINT_LENS"},
             {kSurfaceDispersion, "GLINT_DISPERSION"},
             {kSurfaceGlassGroup, "GLINT_GLASS_GROUP"},
             {kSurfaceVeil, "GLINT_VEIL"}}};
}

ProgramVariants modelVariants() {
    return {"mesh.vert.glsl", "mesh.frag.glsl", {{kSurfaceAnisotropic, "GLINT_ANISOTROPIC"}}};
}

unsigned shadingFeatures(const Material& material) {
    if (material.transmission > 0.0f) {
        if (material.thickness <= 0.0f) return kSurfaceGlass;
        return kSurfaceGlass | kSurfaceLens | (material.dispersion > 0.0f ? unsigned{kSurfaceDispersion} : 0u);
    }
    return material.anisotropy > 0.0f ? unsigned{kSurfaceAnisotropic} : 0u;  // glass shades no brushed highlight
}

ProgramVariants postVariants() {
    return {"fullscreen.vert.glsl",
            "tonemap.frag.glsl",
            {{kPostAces, "GLINT_TONE_ACES"},
             {kPostReinhard, "GLINT_TONE_REINHARD"},
             {kPostClamp, "GLINT_TONE_CLAMP"},
             {kPostDither, "GLINT_DITHER"},
             {kPostBloom, "GLINT_BLOOM"}}};
}

}  // namespace glint
