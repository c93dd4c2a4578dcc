#include "height_field_reference.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace glint {

constexpr int kParallaxLayers = 8;  // as in height_field.glsl

HeightMap::HeightMap(const Rgba8Image& image) : width_(image.width()), height_(image.height()) {
    heights_.reserve(static_cast<std::size_t>(width_) * height_);
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) heights_.push_back(static_cast<float>(image.at(x, y).r) / 255.0f);
    }
}

float HeightMap::at(int x, int y) const {
    const int wrappedX = ((x % width_) + width_) % width_, wrappedY = ((y % height_) + height_) % height_;
    return heights_[static_cast<std::size_t>(wrappedY) * width_ + wrappedX];
}

float HeightMap::sample(glm::vec2 uv) const {
    const float x = uv.x * static_cast<float>(width_) - 0.5f, y = uv.y * static_cast<float>(height_) - 0.5f;
    const float x0 = std::floor(x), y0 = std::floor(y);
    const float fx = x - x0, fy = y - y0;
    const int i = static_cast<int>(x0), j = static_cast<int>(y0);
    const float top = at(i, j) + (at(i + 1, j) - at(i, j)) * fx;
    const float bottom = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * fx;
    return top + (bottom - top) * fy;
}

glm::vec2 HeightMap::texel() const { return {1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_)}; }

glm::vec2 referenceHeightGradient(const HeightMap& heights, glm::vec2 uv) {
    const glm::vec2 texel = heights.texel();
    return {0.5f * (heights.sample(uv + glm::vec2(texel.x, 0.0f)) - heights.sample(uv - glm::vec2(texel.x, 0.0f))),
            0.5f * (heights.sample(uv + glm::vec2(0.0f, texel.y)) - heights.sample(uv - glm::vec2(0.0f, texel.y)))};
}

glm::vec3 referenceTiltedNormal(glm::vec3 normal, glm::vec2 slope, float depthPixels) {
    return glm::normalize(normal - depthPixels * glm::vec3(slope, 0.0f) * normal.z);
}

glm::vec2 referenceParallaxUv(const HeightMap& heights, glm::vec2 uv, glm::vec3 toViewer, float depthPixels) {
    const glm::vec2 sideways = glm::vec2(toViewer) / std::max(toViewer.z, glm::length(glm::vec2(toViewer)));
    const glm::vec2 step = glm::vec2(-sideways.x, sideways.y) * heights.texel() *
                           (depthPixels / static_cast<float>(kParallaxLayers));
    const float layerDepth = 1.0f / static_cast<float>(kParallaxLayers);
    glm::vec2 at = uv;
    float rayDepth = 0.0f;
    float reliefDepth = 1.0f - heights.sample(at);
    float previousGap = 0.0f;
    for (int i = 0; i < kParallaxLayers && rayDepth < reliefDepth; ++i) {
        previousGap = reliefDepth - rayDepth;
        at += step;
        rayDepth += layerDepth;
        reliefDepth = 1.0f - heights.sample(at);
    }
    if (rayDepth == 0.0f) return uv;
    const float overshoot = rayDepth - reliefDepth;
    return at - step * (overshoot / (overshoot + previousGap));
}

}  // namespace glint
