#pragma once
// A slow, double-precision stitch written from the definitions (CONVENTIONS.md, seed eq. 4.2 and 4.5,
// camera/stitch.h) with no tables and no code shared with the stage: the brute-force reference for
// tests/camera/stitch_test.cpp.
#include "camera/camera_model.h"
#include "camera/stitch.h"

#include <glint/Image.h>

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glint::reference {

struct D3 {
    double x, y, z;
};

inline D3 normalise(D3 d) {
    const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return {d.x / n, d.y / n, d.z / n};
}

// CONVENTIONS.md equirect: theta = pi v, phi = 2 pi (u - 1/2), d = (sin t sin p, cos t, -sin t cos p).
inline D3 equirectDirection(int x, int y, int width, int height) {
    const double theta = std::numbers::pi * (y + 0.5) / height;
    const double phi = 2.0 * std::numbers::pi * ((x + 0.5) / width - 0.5);
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

// Camera frames: front (x, y, z)_c = (-x, -y, z), back (x, -y, -z).
inline D3 toCamera(bool front, D3 d) { return front ? D3{-d.x, -d.y, d.z} : D3{d.x, -d.y, -d.z}; }
inline D3 fromCamera(bool front, D3 c) { return front ? D3{-c.x, -c.y, c.z} : D3{c.x, -c.y, -c.z}; }

// Eq. 4.5 with m divided by sqrt(2): u = 1/2 + c_x / m, m = sqrt(2) |c + (0, 0, 1)|.
inline void halfUv(D3 c, double& u, double& v) {
    const double m = std::sqrt(2.0) * std::sqrt(c.x * c.x + c.y * c.y + (c.z + 1.0) * (c.z + 1.0));
    u = 0.5 + c.x / m;
    v = 0.5 + c.y / m;
}

// Inverse of halfUv by bisection on the polar angle (no closed form used): the direction at azimuth
// atan2(v - 1/2, u - 1/2) whose image lies at radius |(u, v) - 1/2|.
inline D3 halfDirection(double u, double v) {
    const double du = u - 0.5, dv = v - 0.5;
    const double radius = std::hypot(du, dv);
    const double azimuth = std::atan2(dv, du);
    double low = 0.0, high = std::numbers::pi;
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (low + high);
        double uu, vv;
        halfUv({std::sin(mid) * std::cos(azimuth), std::sin(mid) * std::sin(azimuth), std::cos(mid)}, uu, vv);
        (std::hypot(uu - 0.5, vv - 0.5) < radius ? low : high) = mid;
    }
    const double theta = 0.5 * (low + high);
    return {std::sin(theta) * std::cos(azimuth), std::sin(theta) * std::sin(azimuth), std::cos(theta)};
}

inline D3 dualDirection(int x, int y, int width, int height) {
    const int half = width / 2;
    const bool front = x < half;
    const double u = ((front ? x : x - half) + 0.5) / half, v = (y + 0.5) / height;
    return fromCamera(front, halfDirection(u, v));
}

inline glm::dvec3 bilinear(RadianceView image, double px, double py) {
    const double fx = std::clamp(px - 0.5, 0.0, image.width() - 1.0), fy = std::clamp(py - 0.5, 0.0, image.height() - 1.0);
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const int x1 = std::min(x0 + 1, image.width() - 1), y1 = std::min(y0 + 1, image.height() - 1);
    const double tx = fx - x0, ty = fy - y0;
    const auto at = [&](int x, int y) { return glm::dvec3(image.at(x, y)); };
    return (at(x0, y0) * (1 - tx) + at(x1, y0) * tx) * (1 - ty) + (at(x0, y1) * (1 - tx) + at(x1, y1) * tx) * ty;
}

struct Summary {
    glm::dvec3 mean{0.0};
    glm::dvec3 blocks[6][8];
};

inline Summary summarise(RadianceView image) {
    Summary summary;
    for (int by = 0; by < 6; ++by) {
        for (int bx = 0; bx < 8; ++bx) {
            const int x0 = bx * image.width() / 8, x1 = std::max(x0 + 1, (bx + 1) * image.width() / 8);
            const int y0 = by * image.height() / 6, y1 = std::max(y0 + 1, (by + 1) * image.height() / 6);
            glm::dvec3 sum(0.0);
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) sum += glm::dvec3(image.at(x, y));
            summary.blocks[by][bx] = sum / double((x1 - x0) * (y1 - y0));
        }
    }
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) summary.mean += glm::dvec3(image.at(x, y));
    summary.mean /= double(image.width()) * image.height();
    return summary;
}

inline glm::dvec3 blockBilinear(const Summary& s, double px, double py) {
    const double fx = std::clamp(px - 0.5, 0.0, 7.0), fy = std::clamp(py - 0.5, 0.0, 5.0);
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const int x1 = std::min(x0 + 1, 7), y1 = std::min(y0 + 1, 5);
    const double tx = fx - x0, ty = fy - y0;
    return (s.blocks[y0][x0] * (1 - tx) + s.blocks[y0][x1] * tx) * (1 - ty) + (s.blocks[y1][x0] * (1 - tx) + s.blocks[y1][x1] * tx) * ty;
}

inline double smooth(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

// What a camera shows in a device direction under a fill method (definitions in camera/stitch.h).
inline glm::dvec3 cameraValue(const camera::CameraModel& model, camera::FillMethod fill, RadianceView image,
                              const Summary& summary, D3 d) {
    const bool front = model.facing() == camera::CameraFacing::Front;
    const D3 c = toCamera(front, normalise(d));
    const camera::Intrinsics k = model.intrinsics();
    const int w = model.width(), h = model.height();
    if (fill == camera::FillMethod::Stretch) {
        double u, v;
        halfUv(c, u, v);
        return bilinear(image, u * w, v * h);
    }
    // Polar angles about the optical axis; the border angle on a radial line found by bisection on "inside the
    // image" rather than by the stage's closed form.
    const double theta = std::acos(std::clamp(c.z, -1.0, 1.0));
    const double psi = std::atan2(c.y, c.x);
    const auto pixel = [&](double angle) {
        const double r = std::tan(angle);
        return std::pair{k.cx + k.fx * r * std::cos(psi), k.cy + k.fy * r * std::sin(psi)};
    };
    double low = 0.0, high = std::numbers::pi / 2 - 1e-9;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (low + high);
        const auto [px, py] = pixel(mid);
        (px >= 0 && px <= w && py >= 0 && py <= h ? low : high) = mid;
    }
    const double edge = 0.5 * (low + high);
    if (fill == camera::FillMethod::Mirror) {
        double folded = theta;  // reflect at the border and at the axis until inside
        for (int i = 0; i < 64 && (folded < 0 || folded > edge); ++i) folded = folded > edge ? 2 * edge - folded : -folded;
        const auto [px, py] = pixel(folded);
        return bilinear(image, px, py);
    }
    const double excess = std::max(0.0, theta - edge);
    const auto [px, py] = pixel(std::min(theta, edge));
    const glm::dvec3 sharp = bilinear(image, px, py);
    const glm::dvec3 blurred = blockBilinear(summary, px * 8.0 / w, py * 6.0 / h);
    const double fillWeight = smooth(0, 8 * std::numbers::pi / 180, excess), meanWeight = smooth(0, 60 * std::numbers::pi / 180, excess);
    const glm::dvec3 filled = blurred * (1 - meanWeight) + summary.mean * meanWeight;
    return sharp * (1 - fillWeight) + filled * fillWeight;
}

// Seed eq. 4.2: z > 0.1 front, z < -0.1 back, linear in z between.
inline double frontWeight(D3 d) { return std::clamp((d.z + 0.1) / 0.2, 0.0, 1.0); }

}  // namespace glint::reference
