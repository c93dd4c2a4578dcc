#pragma once
// One consistent set of lighting maps, baked from one environment capture. Every widget reads the same set;
// a new capture produces a new set, never an edit of one in use (see Lighting.h).
#include <glint/Export.h>
#include <glint/Image.h>
#include <glint/Orientation.h>

#include <array>
#include <cstdint>
#include <vector>

namespace glint {

// Nine real SH coefficients per channel, Ramamoorthi & Hanrahan 2001 order and normalisation
// (L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22), in the world frame of CONVENTIONS.md.
struct GLINT_API SphericalHarmonics9 {
    std::array<glm::vec3, 9> coefficients{};

    // Irradiance E(n) at a surface with unit normal n (Ramamoorthi & Hanrahan eq. 13). Divide by pi for the
    // outgoing radiance of a white Lambertian surface.
    glm::vec3 irradiance(glm::vec3 normal) const;
};

enum class DiffuseMethod {
    Convolution,  // cosine convolution of a coarse map with solid-angle weights: the accurate default
    Sh9,          // the smooth SH9 approximation
    SeedApprox,   // the seed's 8x8 downsample with a 2x2 box blur (thesis section 4.2), for comparison
};

struct EnvironmentMaps {
    // Specular chain in the equirect layout. Level k is prefiltered for perceptual roughness k / (levels - 1)
    // with a GGX lobe and has half the width and height of level k-1; level 0 is the mirror reflection map.
    std::vector<RadianceImage> specular;
    // Equirect diffuse map: irradiance / pi, what a white Lambertian surface facing each direction shows.
    RadianceImage diffuse;
    SphericalHarmonics9 sh9;
    DiffuseMethod diffuseMethod = DiffuseMethod::Convolution;
    // The device orientation when the environment was captured (R0 in CONVENTIONS.md).
    Orientation capturedAt;
    // Increases with every bake, so a consumer can tell whether it holds the newest set.
    std::uint64_t generation = 0;
    // The camera exposures this set was made from (front, then back), reduced to at most 160 pixels wide, for
    // inspectors; empty when the environment came from an image or a built-in one.
    std::vector<Rgba8Image> cameraInputs;

    const RadianceImage& reflection() const { return specular.front(); }
};

}  // namespace glint
