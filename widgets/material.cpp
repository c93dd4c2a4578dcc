#include "material.h"

#include <array>

namespace glint {
namespace {

struct NamedMaterial {
    std::string_view name;
    Material material;
};

// Metals take their colour from F0 and have no diffuse term; F0 values are the measured reflectances of
// the metals at normal incidence (linear RGB). Dielectrics reflect about 4% at normal incidence.
constexpr std::array kBuiltins = {
    NamedMaterial{"chrome", {{0.0f, 0.0f, 0.0f}, {0.549f, 0.556f, 0.554f}, 0.08f, 1.0f, 1.0f, true}},
    NamedMaterial{"brushed-metal", {{0.0f, 0.0f, 0.0f}, {0.913f, 0.922f, 0.924f}, 0.35f, 1.0f, 1.0f, true}},
    NamedMaterial{"gold", {{0.0f, 0.0f, 0.0f}, {1.0f, 0.766f, 0.336f}, 0.18f, 1.0f, 1.0f, true}},
    NamedMaterial{"plastic", {{0.45f, 0.45f, 0.45f}, {0.04f, 0.04f, 0.04f}, 0.4f, 1.0f, 1.0f}},
    NamedMaterial{"ceramic", {{0.8f, 0.8f, 0.78f}, {0.04f, 0.04f, 0.04f}, 0.12f, 1.0f, 1.0f}},
    NamedMaterial{"glass", {{0.0f, 0.0f, 0.0f}, {0.04f, 0.04f, 0.04f}, 0.02f, 1.0f, 1.0f, false, 1.0f, 1.5f, 0.0f}},
    NamedMaterial{"frosted-glass",
                  {{0.0f, 0.0f, 0.0f}, {0.04f, 0.04f, 0.04f}, 0.3f, 1.0f, 1.0f, false, 1.0f, 1.5f, 0.45f}},
};

}  // namespace

std::optional<Material> builtinMaterial(std::string_view name) {
    for (const NamedMaterial& entry : kBuiltins) {
        if (entry.name == name) return entry.material;
    }
    return std::nullopt;
}

Material tinted(Material material, glm::vec3 linearTint) {
    if (material.metallic) {
        material.specularColor *= linearTint;
    } else {
        material.albedo *= linearTint;
    }
    return material;
}

std::vector<std::string_view> builtinMaterialNames() {
    std::vector<std::string_view> names;
    for (const NamedMaterial& entry : kBuiltins) names.emplace_back(entry.name);
    return names;
}

}  // namespace glint
