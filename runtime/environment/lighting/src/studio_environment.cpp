#include "lighting/studio_environment.h"

#include "lighting/equirect.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace glint {
namespace {

// A rectangular softbox seen from the centre of the studio: a centre direction, a tangent frame, angular
// half-extents (radians) and an edge softness over which the panel fades to nothing.
struct Softbox {
    glm::vec3 centre;
    glm::vec3 horizontal;  // unit, perpendicular to centre
    float halfWidth;
    float halfHeight;
    float edgeSoftness;
    glm::vec3 radiance;
};

Softbox makeSoftbox(glm::vec3 centre, float halfWidthDegrees, float halfHeightDegrees, float softnessDegrees,
                    glm::vec3 radiance) {
    centre = glm::normalize(centre);
    // Panels hang upright: their horizontal edge is perpendicular to both the world up and the centre.
    glm::vec3 horizontal = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), centre);
    horizontal = glm::length(horizontal) > 1e-4f ? glm::normalize(horizontal) : glm::vec3(1.0f, 0.0f, 0.0f);
    return {centre, horizontal, glm::radians(halfWidthDegrees), glm::radians(halfHeightDegrees),
            glm::radians(softnessDegrees), radiance};
}

// 1 inside |x| < half - softness, 0 beyond half + softness, smooth (C1) in between.
float softEdge(float x, float half, float softness) {
    const float t = std::clamp((std::abs(x) - (half - softness)) / (2.0f * softness), 0.0f, 1.0f);
    return 1.0f - t * t * (3.0f - 2.0f * t);
}

glm::vec3 softboxRadiance(const Softbox& box, glm::vec3 d) {
    const float forward = glm::dot(d, box.centre);
    if (forward <= 0.0f) return glm::vec3(0.0f);
    const glm::vec3 vertical = glm::cross(box.centre, box.horizontal);
    // Angular coordinates on the panel (gnomonic, as a flat panel projects).
    const float s = std::atan2(glm::dot(d, box.horizontal), forward);
    const float t = std::atan2(glm::dot(d, vertical), forward);
    const float mask = softEdge(s, box.halfWidth, box.edgeSoftness) * softEdge(t, box.halfHeight, box.edgeSoftness);
    // Diffusion fabric is a little brighter in the middle than at the seams.
    const float hotspot = 1.0f - 0.15f * (s * s / (box.halfWidth * box.halfWidth) + t * t / (box.halfHeight * box.halfHeight));
    return box.radiance * (mask * std::max(hotspot, 0.7f));
}

// The room without its lights: a neutral-cool ceiling brightening overhead, walls around 0.25, and a warm grey
// floor darkening toward the camera's feet.
glm::vec3 roomRadiance(glm::vec3 d) {
    const glm::vec3 wall(0.27f, 0.27f, 0.28f);
    if (d.y >= 0.0f) {
        const glm::vec3 ceiling(0.80f, 0.86f, 0.95f);
        const float overhead = std::pow(d.y, 1.5f);
        return glm::mix(wall, ceiling, overhead);
    }
    const glm::vec3 floorNearWall(0.13f, 0.115f, 0.10f);
    const glm::vec3 floorBelow(0.055f, 0.05f, 0.045f);
    // A short blend across the horizon keeps the skirting line soft instead of a hard step.
    const float skirting = std::clamp(-d.y / 0.08f, 0.0f, 1.0f);
    const glm::vec3 floor = glm::mix(floorNearWall, floorBelow, std::sqrt(-d.y));
    return glm::mix(wall, floor, skirting * skirting * (3.0f - 2.0f * skirting));
}

// The studio's main light: in front, above and to the left.
Softbox keyLight() { return makeSoftbox({-0.55f, 0.55f, 0.62f}, 22.0f, 15.0f, 4.0f, glm::vec3(10.0f, 9.7f, 9.2f)); }

}  // namespace

// The world frame of CONVENTIONS.md: +z toward the viewer, so a chrome widget facing the viewer mirrors the +z
// hemisphere. The key light hangs in front, above and to the left, a strip light stands front-right, and a wide
// rim light hangs behind (-z) for glass and for surfaces turned away.
RadianceImage makeStudioEnvironment(int width, int height) {
    const std::array<Softbox, 4> lights = {
        keyLight(),
        makeSoftbox({0.78f, 0.10f, 0.62f}, 4.5f, 28.0f, 1.5f, glm::vec3(7.0f, 7.0f, 7.2f)),     // strip
        makeSoftbox({0.25f, 0.45f, -0.86f}, 30.0f, 7.0f, 3.0f, glm::vec3(7.5f, 7.8f, 8.5f)),    // rim
        makeSoftbox({-0.85f, 0.15f, -0.50f}, 14.0f, 18.0f, 5.0f, glm::vec3(2.2f, 2.15f, 2.1f)),  // fill bounce
    };
    RadianceImage image(width, height);
    if (width <= 0 || height <= 0) return image;
    const equirect::Tables tables = equirect::Tables::build(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const glm::vec3 d = tables.texelDirections[static_cast<std::size_t>(y) * width + x];
            glm::vec3 radiance = roomRadiance(d);
            for (const Softbox& light : lights) radiance = glm::max(radiance, softboxRadiance(light, d));
            image.at(x, y) = radiance;
        }
    }
    return image;
}

RadianceImage makeAreaLightEnvironment(int width, int height) {
    RadianceImage image(width, height);
    if (width <= 0 || height <= 0) return image;
    const Softbox light = keyLight();
    const equirect::Tables tables = equirect::Tables::build(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.at(x, y) = softboxRadiance(light, tables.texelDirections[static_cast<std::size_t>(y) * width + x]);
        }
    }
    return image;
}

std::optional<RadianceImage> makeBuiltInEnvironment(std::string_view name, int width, int height) {
    if (name == "default") return makeStudioEnvironment(width, height);
    if (name == "area-light") return makeAreaLightEnvironment(width, height);
    return std::nullopt;
}

}  // namespace glint
