#include "sh9.h"

#include "lighting/equirect.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <numbers>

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

namespace {

// sum over the columns j of row s of L_j exp(i m phi_j), phi_j = 2 pi ((j + 0.5) / W - 0.5), from the row's DFT
// Lhat_m = sum L_j exp(-2 pi i m j / W): conj(Lhat_m) exp(i pi m (1 / W - 1)).
// `phase` is exp(i pi m (1 / W - 1)), the same for every row.
glm::dvec2 rowHarmonic(const EquirectSpectrum& spectrum, int m, int channel, int row, glm::dvec2 phase) {
    const int width = spectrum.width;
    int index = m % width;
    double sign = -1.0;  // conj
    if (index > width / 2) {
        index = width - index;  // Lhat_(W - m) = conj(Lhat_m)
        sign = 1.0;
    }
    const glm::vec2 harmonic = spectrum.harmonic(index, channel, row);
    const double re = harmonic.x;
    const double im = sign * harmonic.y;
    return {re * phase.x - im * phase.y, re * phase.y + im * phase.x};
}

}  // namespace

SphericalHarmonics9 projectSh9(const EquirectSpectrum& equirect) {
    SphericalHarmonics9 sh;
    if (equirect.width <= 0 || equirect.height <= 0) return sh;
    // With x = sin t sin p, y = cos t, z = -sin t cos p, each Y_lm is a function of the row times 1, cos p, sin p,
    // cos 2p or sin 2p; double accumulators, the terms span 1e-3 .. 1e4 over a map.
    std::array<glm::dvec3, 9> sums{};
    std::array<glm::dvec2, 3> phases;
    for (int m = 0; m < 3; ++m) {
        const double angle = std::numbers::pi * m * (1.0 / equirect.width - 1.0);
        phases[static_cast<std::size_t>(m)] = {std::cos(angle), std::sin(angle)};
    }
    for (int s = 0; s < equirect.height; ++s) {
        const double theta = std::numbers::pi * (s + 0.5) / equirect.height;
        const double st = std::sin(theta), ct = std::cos(theta);
        const double solidAngle = equirect::texelSolidAngle(s, equirect.width, equirect.height);
        glm::dvec3 s0(0.0), c1(0.0), s1(0.0), c2(0.0), s2(0.0);
        for (int c = 0; c < 3; ++c) {
            s0[c] = rowHarmonic(equirect, 0, c, s, phases[0]).x;
            const glm::dvec2 first = rowHarmonic(equirect, 1, c, s, phases[1]);
            const glm::dvec2 second = rowHarmonic(equirect, 2, c, s, phases[2]);
            c1[c] = first.x;
            s1[c] = first.y;
            c2[c] = second.x;
            s2[c] = second.y;
        }
        const std::array<glm::dvec3, 9> row{
            0.282095 * s0,
            0.488603 * ct * s0,
            -0.488603 * st * c1,
            0.488603 * st * s1,
            1.092548 * st * ct * s1,
            -1.092548 * st * ct * c1,
            0.315392 * ((1.5 * st * st - 1.0) * s0 + 1.5 * st * st * c2),
            -1.092548 * 0.5 * st * st * s2,
            0.546274 * ((0.5 * st * st - ct * ct) * s0 - 0.5 * st * st * c2),
        };
        for (std::size_t i = 0; i < 9; ++i) sums[i] += row[i] * solidAngle;
    }
    for (std::size_t i = 0; i < 9; ++i) sh.coefficients[i] = glm::vec3(sums[i]);
    return sh;
}

SphericalHarmonics9 projectSh9(const EquirectSpectrum& residual, const PointLights& lights) {
    SphericalHarmonics9 sh = projectSh9(residual);
    for (std::size_t i = 0; i < lights.memberDirections.size(); ++i) {
        const std::array<float, 9> basis = sh9Basis(lights.memberDirections[i]);
        for (std::size_t k = 0; k < 9; ++k) sh.coefficients[k] += basis[k] * lights.memberPower[i];
    }
    return sh;
}

SphericalHarmonics9 projectSh9(RadianceView equirect) {
    EquirectSpectrum spectrum;
    computeSpectrum(equirect, spectrum);
    return projectSh9(spectrum);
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
