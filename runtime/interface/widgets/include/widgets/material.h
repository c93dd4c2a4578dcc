#pragma once
// Surface materials: how a widget takes light from the shared diffuse and reflection maps.
// C = D(n) * albedo * attDiffuse + S(r, roughness) * F(specularColor) * attReflection (CONVENTIONS.md).
#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct Material {
    glm::vec3 albedo{0.0f};         // linear diffuse reflectance
    glm::vec3 specularColor{0.04f}; // linear reflectance at normal incidence (Schlick's F0)
    float roughness = 0.5f;         // perceptual roughness, 0 = mirror, 1 = fully rough
    float attDiffuse = 1.0f;        // the seed's attenuation of the diffuse term
    float attReflection = 1.0f;     // the seed's attenuation of the reflection term
    bool metallic = false;          // metals take their colour from specularColor and have no diffuse term
    float transmission = 0.0f;      // 0 opaque; 1 glass that shows what is behind it
    float indexOfRefraction = 1.5f; // of a transmissive material
    float frost = 0.0f;             // 0 clear glass ... 1 fully diffusing, through the roughness chain
    glm::vec3 transmissionTint{1.0f}; // linear colour of the light that passes through glass
    // Liquid glass: a lensing slab this many UI pixels high, its edge rounded over a quarter circle as wide, that
    // bends what is behind toward its rim (render/src/glass_lens.h); 0 is a flat pane whose bevel shifts it a little.
    float thickness = 0.0f;
    float dispersion = 0.0f;        // of a lens: the index of refraction spreads this much from red to blue
    float anisotropy = 0.0f;        // brushed metal: 0 isotropic ... 1 highlight stretched along the brush
    float brushAngleDegrees = 0.0f; // brush direction in the screen plane, 0 = along x
    // Surface detail maps, as paths resolved against the file that defines the material; empty for none.
    std::string bumpMapPath{};      // a height map; its slope perturbs the normal
    std::string normalMapPath{};    // tangent-space normals
    std::string glossMapPath{};     // scales the reflection term per texel (the seed's texGlossMap)
    float bumpDepth = 1.5f;         // pixels of relief at full height in the bump map
    // The detail maps are read where the view ray meets the bump map's relief (parallax occlusion mapping), so
    // the relief keeps its depth as the viewer moves; needs a bump map.
    bool parallax = false;
    bool operator==(const Material&) const = default;
};

// What a widget sets over the material it names (roughness="0.2" on a button): each value set replaces the
// material's, before the widget's tint applies, as the attributes of a <material> extending it would.
struct MaterialOverrides {
    std::optional<glm::vec3> specularColor;  // linear
    std::optional<float> roughness;
    std::optional<float> attDiffuse;
    std::optional<float> attReflection;
    std::optional<bool> metallic;
    std::optional<float> frost;
    std::optional<float> indexOfRefraction;
    std::optional<float> thickness;
    std::optional<float> dispersion;
    std::optional<float> anisotropy;
    std::optional<float> brushAngleDegrees;
    bool operator==(const MaterialOverrides&) const = default;
};

// The material with every value the overrides set put in its place.
Material overridden(Material material, const MaterialOverrides& overrides);

// A brush angle as markup gives it (radians, parseAngle) in the degrees Material keeps: one conversion for
// <material brush-angle> and the widget's brush-angle, so both give the same material to the bit.
float brushAngleDegrees(float radians);
float brushAngleRadians(float degrees);

// Colours a material's base: the reflectance of a metal, the albedo of a dielectric (whose 4% specular
// reflection stays white), the light passing through glass. `linearTint` is linear RGB.
Material tinted(Material material, glm::vec3 linearTint);

// What glass becomes when transparency is reduced: an opaque dielectric plate lit by the environment like any
// other, dark (albedo 0.05, coloured by the glass's tint) so that the white text glass usually carries keeps its
// contrast, pale (albedo 0.7) under dark `text` (linear; darker than kMidLuminance), and no smoother than roughness
// 0.3, so that it reads as a plate rather than a mirror. Tinted glass (variant="tinted", whose tint is a layer of its
// own, `tintLayer`, linear) becomes a plate of its tint.
Material opaquePlate(const Material& glass, std::optional<glm::vec3> text = std::nullopt,
                     std::optional<glm::vec3> tintLayer = std::nullopt);

// The built-in materials by name ("chrome", "gold", ...), or nothing for an unknown name.
std::optional<Material> builtinMaterial(std::string_view name);
std::vector<std::string_view> builtinMaterialNames();

// The materials a UI's widgets may name: the markup's own <material> definitions, then the built-ins.
struct UiMaterials {
    std::map<std::string, Material, std::less<>> defined;  // the markup's <material> definitions

    std::optional<Material> find(std::string_view name) const;
    // Every name find() knows, for "did you mean".
    std::vector<std::string_view> names() const;
};

}  // namespace glint
