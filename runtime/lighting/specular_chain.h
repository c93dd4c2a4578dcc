#pragma once
// The roughness chain of prefiltered reflection maps (equirect), one level per roughness step.
#include <glint/Image.h>

#include <vector>

namespace glint {

// Prefilters `source` for one perceptual roughness (GGX alpha = roughness^2) with the split-sum assumption
// n = v = r: each output texel is sum L(l) D(h) max(n.l, 0) dOmega / sum D(h) max(n.l, 0) dOmega.
void prefilterGgx(RadianceView source, float roughness, MutableRadianceView destination);

// Level 0 is `mirror` itself; level k has half the size of level k-1 and roughness k / (levels - 1).
std::vector<RadianceImage> buildSpecularChain(RadianceView mirror, int levels);

}  // namespace glint
