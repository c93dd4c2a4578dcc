#pragma once
// Slow, obviously-correct references for the lighting stages, shared by the tests and the bench: double
// precision, trigonometry per texel, no cut-offs, no tables.
#include <glint/Image.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace glint::reference {

constexpr double kPi = std::numbers::pi;

// CONVENTIONS.md equirect: theta = pi v, phi = 2 pi (u - 0.5), d = (sin t sin p, cos t, -sin t cos p).
inline glm::dvec3 texelDirection(int x, int y, int width, int height) {
    const double theta = kPi * (y + 0.5) / height;
    const double phi = 2.0 * kPi * ((x + 0.5) / width - 0.5);
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

inline double texelSolidAngle(int y, int width, int height) {
    return (2.0 * kPi / width) * (std::cos(kPi * y / height) - std::cos(kPi * (y + 1) / height));
}

// The directions and solid angles of every texel of a map, in double precision.
struct Texels {
    std::vector<glm::dvec3> directions;
    std::vector<double> solidAngles;
    std::vector<glm::dvec3> radiance;
};

inline Texels texelsOf(RadianceView map) {
    Texels texels;
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) {
            texels.directions.push_back(texelDirection(x, y, map.width(), map.height()));
            texels.solidAngles.push_back(texelSolidAngle(y, map.width(), map.height()));
            texels.radiance.push_back(glm::dvec3(map.at(x, y)));
        }
    }
    return texels;
}

// D(n) = (1 / pi) sum L(l) max(0, n.l) dOmega over every texel of `source`.
inline void diffuse(RadianceView source, MutableRadianceView out) {
    const Texels texels = texelsOf(source);
    for (int y = 0; y < out.height(); ++y) {
        for (int x = 0; x < out.width(); ++x) {
            const glm::dvec3 n = texelDirection(x, y, out.width(), out.height());
            glm::dvec3 sum(0.0);
            for (std::size_t i = 0; i < texels.directions.size(); ++i) {
                const double cosine = glm::dot(n, texels.directions[i]);
                if (cosine > 0.0) sum += texels.radiance[i] * (cosine * texels.solidAngles[i]);
            }
            out.at(x, y) = glm::vec3(sum / kPi);
        }
    }
}

// The split-sum GGX prefilter, summed over every texel of `source` with no cone:
// sum L D(h) max(n.l, 0) dOmega / sum D(h) max(n.l, 0) dOmega, h = normalize(n + l), alpha = roughness^2.
inline void ggx(RadianceView source, double roughness, MutableRadianceView out) {
    const Texels texels = texelsOf(source);
    const double alphaSquared = roughness * roughness * roughness * roughness;
    for (int y = 0; y < out.height(); ++y) {
        for (int x = 0; x < out.width(); ++x) {
            const glm::dvec3 n = texelDirection(x, y, out.width(), out.height());
            glm::dvec3 sum(0.0);
            double weightSum = 0.0;
            for (std::size_t i = 0; i < texels.directions.size(); ++i) {
                const double cosine = glm::dot(n, texels.directions[i]);
                if (cosine <= 0.0) continue;
                const glm::dvec3 h = glm::normalize(n + texels.directions[i]);
                const double nh = glm::dot(n, h);
                const double denominator = nh * nh * (alphaSquared - 1.0) + 1.0;
                const double weight = alphaSquared / (kPi * denominator * denominator) * cosine * texels.solidAngles[i];
                sum += texels.radiance[i] * weight;
                weightSum += weight;
            }
            out.at(x, y) = glm::vec3(sum / weightSum);
        }
    }
}

struct RelativeError {
    double mean = 0.0;
    double max = 0.0;
    int worstX = 0;
    int worstY = 0;
};

// Per texel, the largest relative error over the three channels; then the mean and max over texels.
inline RelativeError relativeError(RadianceView actual, RadianceView expected) {
    RelativeError error;
    double total = 0.0;
    for (int y = 0; y < expected.height(); ++y) {
        for (int x = 0; x < expected.width(); ++x) {
            double texelError = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double e = expected.at(x, y)[c];
                const double a = actual.at(x, y)[c];
                texelError = std::max(texelError, std::abs(a - e) / std::max(std::abs(e), 1e-12));
            }
            total += texelError;
            if (texelError > error.max) {
                error.max = texelError;
                error.worstX = x;
                error.worstY = y;
            }
        }
    }
    error.mean = total / (static_cast<double>(expected.width()) * expected.height());
    return error;
}

inline double luminance(glm::vec3 rgb) { return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b; }

}  // namespace glint::reference
