#pragma once
// Filters of an equirect map whose weight depends only on the angle between the output direction n and the
// source direction l (zonal kernels): the cosine lobe of the diffuse map and the GGX lobe of the specular chain.
// Each output texel is an exact sum over every source texel (same centres and solid angles as the brute-force
// references), computed per row pair in the longitude-frequency domain (docs/lighting.md, "Zonal filters").
#include "lighting/equirect_spectrum.h"
#include "lighting/point_lights.h"

#include <glint/Image.h>

namespace glint {

struct ZonalKernel {
    enum class Shape {
        ClampedCosine,  // out = (1 / pi) sum L max(0, n.l) dOmega
        Ggx,            // out = sum L D(h) max(0, n.l) dOmega / sum D(h) max(0, n.l) dOmega, n = v = r
    };
    Shape shape = Shape::ClampedCosine;
    double alphaSquared = 0.0;  // Ggx: alpha = roughness^2

    static ZonalKernel clampedCosine() { return {Shape::ClampedCosine, 0.0}; }
    static ZonalKernel ggx(double roughness) { return {Shape::Ggx, roughness * roughness * roughness * roughness}; }
    bool operator==(const ZonalKernel&) const = default;
};

// Filters the map whose spectrum is `source` into `destination` (any size). The tables for one kernel, source
// size and destination size are built on first use and kept for the process (one bake configuration needs six).
// When the destination width does not divide the source width, the largest width that does is filtered and
// resampled to the destination.
void applyZonalFilter(const EquirectSpectrum& source, const ZonalKernel& kernel, MutableRadianceView destination);
// The same for a map whose brightest texels were taken out (takePointLights): `source` is the spectrum of the
// residual and every light's weight is evaluated at its own direction, normalised (GGX) by the same weight sum.
void applyZonalFilter(const EquirectSpectrum& source, const PointLights& lights, const ZonalKernel& kernel,
                      MutableRadianceView destination);

}  // namespace glint
