#include "shading_reference.h"

#include <cstdint>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec2 equirectUv(glm::vec3 d) {
    d = glm::normalize(d);
    return {std::atan2(d.x, -d.z) / (2.0f * kPi) + 0.5f, std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi};
}

glm::vec3 fresnelSchlickRoughness(float cosView, glm::vec3 f0, float roughness) {
    const glm::vec3 grazing = glm::max(glm::vec3(1.0f - roughness), f0);
    return f0 + (grazing - f0) * std::pow(1.0f - cosView, 5.0f);
}

glm::vec3 reflect(glm::vec3 incident, glm::vec3 normal) { return incident - 2.0f * glm::dot(normal, incident) * normal; }

}  // namespace

glm::vec3 sampleEquirectLikeGl(const RadianceImage& map, glm::vec3 direction) {
    const glm::vec2 uv = equirectUv(direction);
    const float x = uv.x * static_cast<float>(map.width()) - 0.5f;
    const float y = uv.y * static_cast<float>(map.height()) - 0.5f;
    const float x0f = std::floor(x), y0f = std::floor(y);
    const float fx = x - x0f, fy = y - y0f;
    auto wrapX = [&](int i) { return ((i % map.width()) + map.width()) % map.width(); };
    auto clampY = [&](int j) { return std::clamp(j, 0, map.height() - 1); };
    const int x0 = wrapX(static_cast<int>(x0f)), x1 = wrapX(static_cast<int>(x0f) + 1);
    const int y0 = clampY(static_cast<int>(y0f)), y1 = clampY(static_cast<int>(y0f) + 1);
    const glm::vec3 top = glm::mix(map.at(x0, y0), map.at(x1, y0), fx);
    const glm::vec3 bottom = glm::mix(map.at(x0, y1), map.at(x1, y1), fx);
    return glm::mix(top, bottom, fy);
}

glm::vec3 referenceDiffuseLight(const ShadingInputs& inputs, glm::vec3 normal) {
    return sampleEquirectLikeGl(inputs.maps->diffuse, inputs.lookupRotation * normal);
}

glm::vec3 referenceSpecularLight(const ShadingInputs& inputs, glm::vec3 reflection, float roughness) {
    const std::vector<RadianceImage>& chain = inputs.maps->specular;
    const float level = std::clamp(roughness, 0.0f, 1.0f) * static_cast<float>(chain.size() - 1);
    const int lower = std::min(static_cast<int>(std::floor(level)), static_cast<int>(chain.size()) - 1);
    const int upper = std::min(lower + 1, static_cast<int>(chain.size()) - 1);
    const glm::vec3 direction = inputs.lookupRotation * reflection;
    return glm::mix(sampleEquirectLikeGl(chain[lower], direction), sampleEquirectLikeGl(chain[upper], direction),
                    level - static_cast<float>(lower));
}

namespace {

float grooveHash(float n) {
    std::uint32_t x = static_cast<std::uint32_t>(static_cast<int>(n) + 0x8000) * 747796405u + 2891336453u;
    x = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
    return static_cast<float>((x >> 22u) ^ x) / 4294967295.0f;
}

}  // namespace

float referenceBrushGrooves(glm::vec2 local, float brushAngleDegrees) {
    const glm::vec2 along(std::cos(glm::radians(brushAngleDegrees)), -std::sin(glm::radians(brushAngleDegrees)));
    const float across = glm::dot(local, glm::vec2(-along.y, along.x)) * 0.8f;
    const float line = std::floor(across);
    const float segment = std::floor(glm::dot(local, along) / 48.0f + 7.0f * grooveHash(line));
    const float here = grooveHash(line) + grooveHash(line + 4099.0f * segment);
    const float next = grooveHash(line + 1.0f) + grooveHash(line + 1.0f + 4099.0f * segment);
    const float t = across - line;
    return here + (next - here) * (t * t * (3.0f - 2.0f * t)) - 1.0f;
}

glm::vec3 referenceShadeSurface(const ShadingInputs& inputs, glm::vec3 normal, glm::vec3 toViewer, const Material& m) {
    const glm::vec3 reflection = reflect(-toViewer, normal);
    const float cosView = std::max(glm::dot(normal, toViewer), 0.0f);
    const glm::vec3 fresnel = fresnelSchlickRoughness(cosView, m.specularColor, m.roughness);
    glm::vec3 specular;
    if (m.anisotropy > 0.0f) {
        const glm::vec3 brush(std::cos(glm::radians(m.brushAngleDegrees)), std::sin(glm::radians(m.brushAngleDegrees)), 0.0f);
        const glm::vec3 tangent = glm::normalize(brush - normal * glm::dot(brush, normal));
        const float spread = m.anisotropy * (0.15f + 0.6f * m.roughness);
        constexpr int kTaps = 7;
        specular = glm::vec3(0.0f);
        for (int i = 0; i < kTaps; ++i) {
            const float t = (static_cast<float>(i) / static_cast<float>(kTaps - 1)) * 2.0f - 1.0f;
            specular += referenceSpecularLight(inputs, glm::normalize(reflection + tangent * (t * spread)),
                                               m.roughness * (1.0f - 0.5f * m.anisotropy));
        }
        specular /= static_cast<float>(kTaps);
    } else {
        specular = referenceSpecularLight(inputs, reflection, m.roughness);
    }
    return referenceDiffuseLight(inputs, normal) * m.albedo * m.attDiffuse + specular * fresnel * m.attReflection;
}

}  // namespace glint
