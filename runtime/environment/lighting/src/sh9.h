#pragma once
// Projection of an equirect environment onto nine real spherical harmonics (Ramamoorthi & Hanrahan 2001).
#include "lighting/equirect_spectrum.h"
#include "lighting/point_lights.h"

#include <glint/EnvironmentMaps.h>

#include <array>

namespace glint {

// The nine basis functions Y_lm at unit direction d, in R&H order, evaluated on the world frame's (x, y, z).
std::array<float, 9> sh9Basis(glm::vec3 direction);

// L_lm = sum over texels of L(d) Y_lm(d) dOmega, with the texel solid angles of the equirect layout. The nine
// functions hold longitude harmonics 0..2 only, so the sum over a row is read from the row's spectrum.
SphericalHarmonics9 projectSh9(RadianceView equirect);
SphericalHarmonics9 projectSh9(const EquirectSpectrum& equirect);
// The projection of a map whose brightest texels were taken out: the residual's spectrum plus the lights'
// terms L Y_lm dOmega at their own directions.
SphericalHarmonics9 projectSh9(const EquirectSpectrum& residual, const PointLights& lights);

}  // namespace glint
