#pragma once
// Diffuse (irradiance / pi) maps in the equirect layout, by the three methods of DiffuseMethod.
#include "lighting/equirect_spectrum.h"
#include "lighting/point_lights.h"

#include <glint/EnvironmentMaps.h>

namespace glint {

// D(n) = (1 / pi) * sum over the texels of `source` of L(l) max(0, n.l) dOmega (any equirect size; a source whose
// width the output's does not divide is filtered at the largest width that divides it, then resampled). Its
// brightest texels are summed at their own directions, the rest through its spectrum (point_lights.h).
void convolveDiffuse(RadianceView source, MutableRadianceView diffuse);
// The same from the spectrum of the source without its brightest texels and those texels, when a bake has them
// already.
void convolveDiffuse(const EquirectSpectrum& residual, const PointLights& lights, MutableRadianceView diffuse);

// D(n) = E_sh9(n) / pi, clamped at zero where the SH9 approximation rings negative.
void diffuseFromSh9(const SphericalHarmonics9& sh9, MutableRadianceView diffuse);

// The seed's approximated diffuse convolution map (thesis section 4.2): resize to 8x8, blur with a 2x2 box,
// then stretch to the output size. Kept for comparison only.
void seedApproxDiffuse(RadianceView source, MutableRadianceView diffuse);

}  // namespace glint
