#include "lighting/sh9.h"

#include "lighting/equirect.h"

#include <glm/vec3.hpp>

namespace glint {

std::array<float, 9> sh9Basis(glm::vec3 d) {
    // Ramamoorthi & Hanrahan 2001, eq. 3 constants, on the world frame's (x, y, z) (CONVENTIONS.md).
    return {
        0.282095f,                              // L00
        0.488603f * d.y,                        // L1-1
        0.488603f * d.z,                        // L10
        0.488603f * d.x,                        // L11
        1.092548f * d.x * d.y,                  // L2-2
        1.092548f * d.y * d.z,                  // L2-1
        0.315392f * (3.0f * d.z * d.z - 1.0f),  // L20
        1.092548f * d.x * d.z,                  // L21
        0.546274f * (d.x * d.x - d.y * d.y),    // L22
    };
}

SphericalHarmonics9 projectSh9(RadianceView equirect) {
    SphericalHarmonics9 sh;
    if (equirect.empty()) return sh;
    const equirect::Tables tables = equirect::Tables::build(equirect.width(), equirect.height());
    // Double accumulators: a 1024x512 map sums half a million terms whose magnitudes span 1e-3 .. 1e4.
    std::array<glm::dvec3, 9> sums{};
    for (int y = 0; y < equirect.height(); ++y) {
        const glm::vec3* row = equirect.row(y);
        const glm::vec3* directions = tables.texelDirections.data() + static_cast<std::ptrdiff_t>(y) * equirect.width();
        glm::dvec3 rowSums[9]{};
        for (int x = 0; x < equirect.width(); ++x) {
            const std::array<float, 9> basis = sh9Basis(directions[x]);
            const glm::dvec3 radiance(row[x]);
            for (std::size_t i = 0; i < 9; ++i) rowSums[i] += radiance * static_cast<double>(basis[i]);
        }
        const double solidAngle = equirect::texelSolidAngle(y, equirect.width(), equirect.height());
        for (std::size_t i = 0; i < 9; ++i) sums[i] += rowSums[i] * solidAngle;
    }
    for (std::size_t i = 0; i < 9; ++i) sh.coefficients[i] = glm::vec3(sums[i]);
    return sh;
}

glm::vec3 SphericalHarmonics9::irradiance(glm::vec3 n) const {
    // Ramamoorthi & Hanrahan 2001, eq. 13.
    constexpr float c1 = 0.429043f;
    constexpr float c2 = 0.511664f;
    constexpr float c3 = 0.743125f;
    constexpr float c4 = 0.886227f;
    constexpr float c5 = 0.247708f;
    const auto& L = coefficients;
    return c1 * L[8] * (n.x * n.x - n.y * n.y) + c3 * L[6] * (n.z * n.z) + c4 * L[0] - c5 * L[6] +
           2.0f * c1 * (L[4] * (n.x * n.y) + L[7] * (n.x * n.z) + L[5] * (n.y * n.z)) +
           2.0f * c2 * (L[3] * n.x + L[1] * n.y + L[2] * n.z);
}

}  // namespace glint
