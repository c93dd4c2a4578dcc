#pragma once
// The roughness chain of prefiltered reflection maps (equirect), one level per roughness step.
#include "lighting/equirect_spectrum.h"
#include "lighting/point_lights.h"

#include <glint/Image.h>

#include <vector>

namespace glint {

// Rough levels are filtered from the mirror itself up to this width, from a copy this wide above it.
inline constexpr int kMaxSpecularSourceWidth = 256;

// Prefilters `source` for one perceptual roughness (GGX alpha = roughness^2) with the split-sum assumption
// n = v = r: each output texel is sum L(l) D(h) max(n.l, 0) dOmega / sum D(h) max(n.l, 0) dOmega over every
// texel of `source`, its brightest texels at their own directions (point_lights.h). Roughness 0 is `source`
// resampled.
void prefilterGgx(RadianceView source, float roughness, MutableRadianceView destination);

// Level 0 is `mirror` itself; level k has half the size of level k-1 and roughness k / (levels - 1), filtered
// from `residual`, the spectrum of the mirror (or of its kMaxSpecularSourceWidth copy when it is wider) without
// `lights`, its brightest texels (or the environment's, when the mirror is a copy of a larger one).
std::vector<RadianceImage> buildSpecularChain(RadianceView mirror, const EquirectSpectrum& residual,
                                              const PointLights& lights, int levels);
// The same, with `mirror` moved into level 0 instead of copied.
std::vector<RadianceImage> buildSpecularChain(RadianceImage mirror, const EquirectSpectrum& residual,
                                              const PointLights& lights, int levels);
// The same, taking the mirror's lights and transforming the rest (or its copy) first.
std::vector<RadianceImage> buildSpecularChain(RadianceView mirror, int levels);

// The spectrum buildSpecularChain filters from: of `residual`, the mirror without its lights (or the mirror
// itself when it has none), or of its kMaxSpecularSourceWidth copy when it is wider.
void specularSourceSpectrum(RadianceView residual, EquirectSpectrum& out);

}  // namespace glint
