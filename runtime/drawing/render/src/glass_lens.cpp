#include "glass_lens.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace glint {

float lensHeight(float inset, float thickness) {
    if (inset <= 0.0f) return 0.0f;
    if (inset >= thickness) return thickness;
    const float fromCentre = thickness - inset;  // of the rim's circle, across the screen
    return std::sqrt(thickness * thickness - fromCentre * fromCentre);
}

glm::vec3 lensNormal(glm::vec2 outwardScreen, float inset, float thickness) {
    // On the circle the normal points from its centre, which lies `thickness` inside the edge on the screen.
    const float s = std::clamp(1.0f - inset / thickness, 0.0f, 1.0f);
    return {outwardScreen.x * s, -outwardScreen.y * s, std::sqrt(std::max(1.0f - s * s, 0.0f))};
}

glm::vec3 refractLikeGlsl(glm::vec3 incident, glm::vec3 normal, float eta) {
    const float cosine = glm::dot(normal, incident);
    const float k = 1.0f - eta * eta * (1.0f - cosine * cosine);
    if (k < 0.0f) return glm::vec3(0.0f);
    return eta * incident - (eta * cosine + std::sqrt(k)) * normal;
}

namespace {

// Sideways travel, per unit of height, of a ray refracted into glass of index `ior` by a face of `normal`.
glm::vec2 sidewaysPerHeight(glm::vec3 toViewer, glm::vec3 normal, float ior) {
    const glm::vec3 inside = refractLikeGlsl(-toViewer, normal, 1.0f / ior);
    return glm::vec2(inside) / std::max(-inside.z, 1e-4f);
}

}  // namespace

glm::vec2 lensOffset(glm::vec3 toViewer, glm::vec2 outwardScreen, float inset, float thickness, float ior) {
    const float height = lensHeight(inset, thickness);
    const glm::vec3 normal = lensNormal(outwardScreen, inset, thickness);
    return height * (sidewaysPerHeight(toViewer, normal, ior) - sidewaysPerHeight(toViewer, {0.0f, 0.0f, 1.0f}, ior));
}

glm::vec3 lensExitDirection(glm::vec3 toViewer, glm::vec3 normal, float ior) {
    const glm::vec3 inside = refractLikeGlsl(-toViewer, normal, 1.0f / ior);
    const glm::vec3 out = refractLikeGlsl(inside, {0.0f, 0.0f, 1.0f}, ior);
    // Past the critical angle the back face reflects the ray back into the glass; it leaves through the front.
    return out == glm::vec3(0.0f) ? glm::vec3(inside.x, inside.y, -inside.z) : out;
}

glm::vec3 dispersedIndices(float ior, float dispersion) {
    return {ior - 0.5f * dispersion, ior, ior + 0.5f * dispersion};
}

float roundedRectDistance(glm::vec2 p, glm::vec2 halfSize, float radius, glm::vec2& outward) {
    const glm::vec2 q = glm::abs(p) - halfSize + radius;
    const glm::vec2 side(p.x < 0.0f ? -1.0f : 1.0f, p.y < 0.0f ? -1.0f : 1.0f);
    if (q.x > 0.0f && q.y > 0.0f) {
        outward = side * glm::normalize(q);
        return glm::length(q) - radius;
    }
    outward = q.x > q.y ? glm::vec2(side.x, 0.0f) : glm::vec2(0.0f, side.y);
    return std::max(q.x, q.y) - radius;
}

}  // namespace glint
