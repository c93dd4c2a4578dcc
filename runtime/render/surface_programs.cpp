#include "render/surface_programs.h"

#include "widgets/material.h"

#include <string_view>
#include <vector>

namespace glint {
namespace {

struct FeatureDefine {
    SurfaceFeature feature;
    std::string_view define;
};

constexpr FeatureDefine kDefines[] = {
    {kSurfaceGlass, "GLINT_GLASS"},         {kSurfaceAnisotropic, "GLINT_ANISOTROPIC"},
    {kSurfaceBumpMap, "GLINT_BUMP_MAP"},    {kSurfaceNormalMap, "GLINT_NORMAL_MAP"},
    {kSurfaceGlossMap, "GLINT_GLOSS_MAP"},  {kSurfaceParallax, "GLINT_PARALLAX"},
    {kSurfaceTextRelief, "GLINT_TEXT_RELIEF"},
};

std::vector<std::string_view> definesOf(unsigned features) {
    std::vector<std::string_view> defines;
    for (const FeatureDefine& entry : kDefines) {
        if (features & entry.feature) defines.push_back(entry.define);
    }
    return defines;
}

Result<gl::Program> buildVariant(std::string_view vertex, std::string_view fragment, unsigned features) {
    const std::vector<std::string_view> defines = definesOf(features);
    return gl::buildProgram(vertex, fragment, gl::embeddedShaders(), defines);
}

}  // namespace

unsigned shadingFeatures(const Material& material) {
    unsigned features = 0;
    if (material.transmission > 0.0f) features |= kSurfaceGlass;
    else if (material.anisotropy > 0.0f) features |= kSurfaceAnisotropic;  // glass shades no brushed highlight
    return features;
}

Result<SurfacePrograms> SurfacePrograms::create() {
    SurfacePrograms programs;
    for (unsigned features : {0u, unsigned{kSurfaceAnisotropic}, unsigned{kSurfaceGlass}}) {
        Result<const gl::Program*> built = programs.surface(features);
        if (!built) return Error{built.error()};
    }
    Result<gl::Program> plain = buildVariant("mesh.vert.glsl", "mesh.frag.glsl", 0);
    if (!plain) return Error{plain.error()};
    Result<gl::Program> brushed = buildVariant("mesh.vert.glsl", "mesh.frag.glsl", kSurfaceAnisotropic);
    if (!brushed) return Error{brushed.error()};
    programs.plainModel_ = std::move(plain).value();
    programs.brushedModel_ = std::move(brushed).value();
    return programs;
}

Result<const gl::Program*> SurfacePrograms::surface(unsigned features) {
    if (const auto found = surfaces_.find(features); found != surfaces_.end()) return &found->second;
    Result<gl::Program> built = buildVariant("surface.vert.glsl", "widget.frag.glsl", features);
    if (!built) return Error{built.error()};
    return &surfaces_.emplace(features, std::move(built).value()).first->second;
}

const gl::Program& SurfacePrograms::model(unsigned features) const {
    return (features & kSurfaceAnisotropic) ? brushedModel_ : plainModel_;
}

}  // namespace glint
