#include "camera/dual_hemisphere.h"

#include "lighting/equirect.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace glint::dual {

using camera::CameraFacing;

glm::vec2 halfUvFromFacingDirection(glm::vec3 c) {
    // m = sqrt(2) |c + (0, 0, 1)| = sqrt(2) sqrt(2 + 2 c_z) for a unit c; guarded at the opposite pole.
    const float m = std::sqrt(2.0f) * std::sqrt(std::max(c.x * c.x + c.y * c.y + (c.z + 1.0f) * (c.z + 1.0f), 1e-12f));
    return {0.5f + c.x / m, 0.5f + c.y / m};
}

glm::vec3 facingDirectionFromHalfUv(glm::vec2 uv) {
    // Inverse Lambert projection with X = 2 sqrt(2) (u - 1/2): rho^2 = X^2 + Y^2 <= 4 inside the square.
    const float sx = 2.0f * std::sqrt(2.0f) * (uv.x - 0.5f);
    const float sy = 2.0f * std::sqrt(2.0f) * (uv.y - 0.5f);
    const float rho2 = std::min(sx * sx + sy * sy, 4.0f);
    const float k = std::sqrt(std::max(0.0f, 1.0f - 0.25f * rho2));
    return glm::normalize(glm::vec3(k * sx, k * sy, 1.0f - 0.5f * rho2));
}

glm::vec3 texelDirection(int x, int y, int width, int height) {
    const int half = width / 2;
    const bool front = x < half;
    const int localX = front ? x : x - half;
    const glm::vec2 uv((static_cast<float>(localX) + 0.5f) / static_cast<float>(half),
                       (static_cast<float>(y) + 0.5f) / static_cast<float>(height));
    return camera::facingToDevice(front ? CameraFacing::Front : CameraFacing::Back, facingDirectionFromHalfUv(uv));
}

double texelSolidAngle(int width, int height) {
    // dOmega = 8 dA for the equal-area mapping with the half as the unit square.
    return 8.0 / (static_cast<double>(width / 2) * static_cast<double>(height));
}

float frontWeight(glm::vec3 direction, float blendHalfWidth) {
    if (blendHalfWidth <= 0.0f) return direction.z >= 0.0f ? 1.0f : 0.0f;
    return std::clamp((direction.z + blendHalfWidth) / (2.0f * blendHalfWidth), 0.0f, 1.0f);
}

namespace {

glm::vec3 sampleHalf(RadianceView map, int offsetX, int halfWidth, glm::vec2 uv) {
    const float fx = std::clamp(uv.x * static_cast<float>(halfWidth) - 0.5f, 0.0f, static_cast<float>(halfWidth - 1));
    const float fy = std::clamp(uv.y * static_cast<float>(map.height()) - 0.5f, 0.0f, static_cast<float>(map.height() - 1));
    const int x0 = static_cast<int>(fx);
    const int y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, halfWidth - 1);
    const int y1 = std::min(y0 + 1, map.height() - 1);
    const float tx = fx - static_cast<float>(x0);
    const float ty = fy - static_cast<float>(y0);
    const glm::vec3 top = map.at(offsetX + x0, y0) * (1.0f - tx) + map.at(offsetX + x1, y0) * tx;
    const glm::vec3 bottom = map.at(offsetX + x0, y1) * (1.0f - tx) + map.at(offsetX + x1, y1) * tx;
    return top * (1.0f - ty) + bottom * ty;
}

}  // namespace

glm::vec3 sample(RadianceView dualMap, glm::vec3 direction, float blendHalfWidth) {
    const int half = dualMap.width() / 2;
    const float front = frontWeight(direction, blendHalfWidth);
    glm::vec3 value(0.0f);
    if (front > 0.0f) {
        const glm::vec2 uv = halfUvFromFacingDirection(camera::deviceToFacing(CameraFacing::Front, direction));
        value += front * sampleHalf(dualMap, 0, half, uv);
    }
    if (front < 1.0f) {
        const glm::vec2 uv = halfUvFromFacingDirection(camera::deviceToFacing(CameraFacing::Back, direction));
        value += (1.0f - front) * sampleHalf(dualMap, half, half, uv);
    }
    return value;
}

void toEquirect(RadianceView dualMap, MutableRadianceView equirect) {
    for (int y = 0; y < equirect.height(); ++y) {
        for (int x = 0; x < equirect.width(); ++x) {
            const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(equirect.width()),
                               (static_cast<float>(y) + 0.5f) / static_cast<float>(equirect.height()));
            equirect.at(x, y) = sample(dualMap, equirect::directionFromUv(uv));
        }
    }
}

}  // namespace glint::dual
