#pragma once
// The shading function of shaders/shading.glsl in C++, texel for texel: the reference the GL output is tested
// against (tests/render/shading_reference_test.cpp), so a change to either side shows up as a failing test.
#include <glint/EnvironmentMaps.h>

#include "widgets/material.h"

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint {

struct ShadingInputs {
    const EnvironmentMaps* maps = nullptr;
    glm::mat3 lookupRotation{1.0f};  // R0 * R^-1
};

// Bilinear lookup of an equirect map as GL samples it: texel centres at (i + 0.5) / size, u repeats, v clamps.
glm::vec3 sampleEquirectLikeGl(const RadianceImage& map, glm::vec3 direction);

// diffuseLight() and specularLight() of environment_lookup.glsl; the chain is sampled trilinearly at
// roughness * (levels - 1).
glm::vec3 referenceDiffuseLight(const ShadingInputs& inputs, glm::vec3 normal);
glm::vec3 referenceSpecularLight(const ShadingInputs& inputs, glm::vec3 reflection, float roughness);

// brushGrooves() of widget.frag.glsl: -1 .. 1 at `local` (pixels from the widget's centre, y down) for a brush at
// `brushAngleDegrees`; a brushed surface's attReflection is scaled by 1 + 0.35 * anisotropy * this.
float referenceBrushGrooves(glm::vec2 local, float brushAngleDegrees);

// shadeSurface() of shading.glsl: linear radiance leaving the surface toward the viewer.
glm::vec3 referenceShadeSurface(const ShadingInputs& inputs, glm::vec3 normal, glm::vec3 toViewer, const Material& m);

}  // namespace glint
