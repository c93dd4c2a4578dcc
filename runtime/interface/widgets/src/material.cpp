#include "widgets/material.h"

#include <glint/Color.h>

#include <glm/common.hpp>

#include <algorithm>
#include <array>

namespace glint {
namespace {

struct NamedMaterial {
    std::string_view name;
    Material material;
};

// Metals take their colour from F0 and have no diffuse term; F0 values are the measured reflectances of
// the metals at normal incidence (linear RGB). Dielectrics reflect about 4% at normal incidence.
const std::array kBuiltins = {
    NamedMaterial{"chrome", {.specularColor = {0.549f, 0.556f, 0.554f}, .roughness = 0.08f, .metallic = true}},
    NamedMaterial{"brushed-metal", {.specularColor = {0.913f, 0.922f, 0.924f}, .roughness = 0.3f, .metallic = true,
                                    .anisotropy = 0.8f}},
    NamedMaterial{"gold", {.specularColor = {1.0f, 0.766f, 0.336f}, .roughness = 0.18f, .metallic = true}},
    NamedMaterial{"plastic", {.albedo = {0.45f, 0.45f, 0.45f}, .specularColor = {0.04f, 0.04f, 0.04f}, .roughness = 0.4f}},
    NamedMaterial{"ceramic", {.albedo = {0.8f, 0.8f, 0.78f}, .specularColor = {0.04f, 0.04f, 0.04f}, .roughness = 0.12f}},
    NamedMaterial{"glass", {.specularColor = {0.04f, 0.04f, 0.04f}, .roughness = 0.02f, .transmission = 1.0f}},
    NamedMaterial{"frosted-glass", {.specularColor = {0.04f, 0.04f, 0.04f}, .roughness = 0.3f, .transmission = 1.0f,
                                    .frost = 0.45f}},
    NamedMaterial{"liquid-glass", {.specularColor = {0.04f, 0.04f, 0.04f}, .roughness = 0.05f, .transmission = 1.0f,
                                   .frost = 0.08f, .thickness = 24.0f, .dispersion = 0.04f}},
};

}  // namespace

std::optional<Material> builtinMaterial(std::string_view name) {
    for (const NamedMaterial& entry : kBuiltins) {
        if (entry.name == name) return entry.material;
    }
    return std::nullopt;
}

Material tinted(Material material, glm::vec3 linearTint) {
    if (material.transmission > 0.0f) {
        material.transmissionTint *= linearTint;
    } else if (material.metallic) {
        material.specularColor *= linearTint;
    } else {
        material.albedo *= linearTint;
    }
    return material;
}

Material overridden(Material material, const MaterialOverrides& overrides) {
    material.specularColor = overrides.specularColor.value_or(material.specularColor);
    material.roughness = overrides.roughness.value_or(material.roughness);
    material.attDiffuse = overrides.attDiffuse.value_or(material.attDiffuse);
    material.attReflection = overrides.attReflection.value_or(material.attReflection);
    material.metallic = overrides.metallic.value_or(material.metallic);
    material.frost = overrides.frost.value_or(material.frost);
    material.indexOfRefraction = overrides.indexOfRefraction.value_or(material.indexOfRefraction);
    material.thickness = overrides.thickness.value_or(material.thickness);
    material.dispersion = overrides.dispersion.value_or(material.dispersion);
    material.anisotropy = overrides.anisotropy.value_or(material.anisotropy);
    material.brushAngleDegrees = overrides.brushAngleDegrees.value_or(material.brushAngleDegrees);
    return material;
}

constexpr float kDegreesPerRadian = 180.0f / 3.14159265358979f;
float brushAngleDegrees(float radians) { return radians * kDegreesPerRadian; }
float brushAngleRadians(float degrees) { return degrees / kDegreesPerRadian; }

// Under dark text the plate is pale, of albedo kPalePlate (a tinted glass's plate its tint lightened by half), so that
// the text dark glass would have lost keeps its contrast; under light text, or none, it is dark.
constexpr float kPalePlate = 0.7f;

Material opaquePlate(const Material& glass, std::optional<glm::vec3> text, std::optional<glm::vec3> tintLayer) {
    const bool darkText = text && relativeLuminance(*text) < kMidLuminance;
    const glm::vec3 pale = kPalePlate * glm::mix(glass.transmissionTint, glm::vec3(1.0f), 0.5f);
    const glm::vec3 albedo = tintLayer ? glm::min(*tintLayer, glm::vec3(1.0f))
                                       : darkText ? pale : 0.05f * glass.transmissionTint;
    return {.albedo = albedo, .specularColor = glass.specularColor,
            .roughness = std::max(glass.roughness, 0.3f), .attDiffuse = glass.attDiffuse,
            .attReflection = glass.attReflection};
}

std::vector<std::string_view> builtinMaterialNames() {
    std::vector<std::string_view> names;
    for (const NamedMaterial& entry : kBuiltins) names.emplace_back(entry.name);
    return names;
}

std::optional<Material> UiMaterials::find(std::string_view name) const {
    const auto found = defined.find(name);
    if (found != defined.end()) return found->second;
    return builtinMaterial(name);
}

std::vector<std::string_view> UiMaterials::names() const {
    std::vector<std::string_view> all = builtinMaterialNames();
    for (const auto& entry : defined) all.push_back(entry.first);
    return all;
}

}  // namespace glint
