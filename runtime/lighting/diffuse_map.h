#pragma once
// Diffuse (irradiance / pi) maps in the equirect layout, by the three methods of DiffuseMethod.
#include <glint/EnvironmentMaps.h>

namespace glint {

// D(n) = (1 / pi) * integral of L(l) max(0, n.l) dOmega, summed over the texels of `source` (any equirect
// size; a coarse copy of the environment is enough because the cosine kernel is smooth).
void convolveDiffuse(RadianceView source, MutableRadianceView diffuse);

// D(n) = E_sh9(n) / pi, clamped at zero where the SH9 approximation rings negative.
void diffuseFromSh9(const SphericalHarmonics9& sh9, MutableRadianceView diffuse);

// The seed's approximated diffuse convolution map (thesis section 4.2): resize to 8x8, blur with a 2x2 box,
// then stretch to the output size. Kept for comparison only.
void seedApproxDiffuse(RadianceView source, MutableRadianceView diffuse);

}  // namespace glint
