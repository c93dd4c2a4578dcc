#pragma once
// The height-field maths of shaders/height_field.glsl in C++, texel for texel: bump slopes and parallax occlusion
// mapping over a detail map sampled as GL samples it. tests/render/parallax_test.cpp pins the shader to it.
#include <glint/Image.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace glint {

// The red channel of an RGBA8 detail map as GL reads it (code / 255), sampled bilinearly at level 0 with texel
// centres at (i + 0.5) / size, repeating in both axes.
class HeightMap {
public:
    explicit HeightMap(const Rgba8Image& image);
    float sample(glm::vec2 uv) const;
    glm::vec2 texel() const;  // one texel in texture units

private:
    float at(int x, int y) const;
    int width_ = 0, height_ = 0;
    std::vector<float> heights_;
};

// heightGradient(), tiltedNormal() and parallaxUv() of height_field.glsl.
glm::vec2 referenceHeightGradient(const HeightMap& heights, glm::vec2 uv);
glm::vec3 referenceTiltedNormal(glm::vec3 normal, glm::vec2 slope, float depthPixels);
glm::vec2 referenceParallaxUv(const HeightMap& heights, glm::vec2 uv, glm::vec3 toViewer, float depthPixels);

}  // namespace glint
