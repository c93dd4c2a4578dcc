#pragma once
// The brightest texels of an environment (a sun, bare lamps), taken out of it so that the filters sum them at
// their own directions while the rest is filtered from its copy at the filters' size (docs/lighting.md, "Bright
// texels"). A copy moves a texel by up to half of its own texel, which puts a sun on the wrong side of some
// normals' horizon; and the zonal filter's dropped harmonics, small against a row's weight, are not small against
// a texel 1e5 times the map's mean.
#include <glint/Image.h>

#include <glm/ext/vector_int2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace glint {

// A texel is bright when its luminance exceeds this many times the map's mean luminance (solid-angle weighted).
// What stays in the residual then moves a ground-facing texel's diffuse value by under 0.1% (docs/lighting.md);
// a clipped camera map has none.
inline constexpr double kLightBrightness = 100.0;
// At most this many lights: each costs one weight per output texel of every filtered map. More bright texels than
// that are merged into clusters of nearby ones, at most kMaxClusterRadius wide; past that the map keeps them all
// and the filters sum them with the rest.
inline constexpr int kMaxLights = 64;
inline constexpr double kMaxClusterRadius = 4.0 * 3.14159265358979323846 / 180.0;
// Only the brightest this many bright texels are taken; the rest stay in the map.
inline constexpr int kMaxBrightTexels = 4096;

// One bright texel, or a cluster of nearby ones.
struct PointLight {
    glm::vec3 direction{0.0f};  // unit: the members' mean direction, weighted by luminance times solid angle
    glm::vec3 power{0.0f};      // sum of the members' radiance times solid angle
    // Per channel, sum of member power times member direction: while every member is above a normal's horizon,
    // the clamped cosine's sum over the members is n . moment, exactly.
    std::array<glm::vec3, 3> moment{};
    float sinRadius = 0.0f;     // sine of the largest angle between `direction` and a member
    int firstMember = 0, memberCount = 0;
};

struct PointLights {
    std::vector<PointLight> lights;
    std::vector<glm::vec3> memberDirections;  // texel centres
    std::vector<glm::vec3> memberPower;       // radiance times the texel's solid angle
    std::vector<glm::ivec2> texels;           // the members' (x, y) in the map they were taken from

    bool empty() const { return lights.empty(); }
};

// The texels of `map` brighter than kLightBrightness times its mean (at most kMaxBrightTexels of the brightest),
// as at most kMaxLights lights. The filters then read the map without them (equirect::resampleWithout of its copy
// at their size, `texels`), so that the residual's sum plus the lights' is the map's sum over every texel.
PointLights takePointLights(RadianceView map);

// What the filters read beside `lights`: the copy of `map` at `destination`'s size with the lights' texels taken
// out (zero).
void resampleWithoutLights(RadianceView map, const PointLights& lights, MutableRadianceView destination);

// What the filters take the spectrum of: `map` itself when it has no lights, else its copy without them, made in
// `storage` (at the map's own size) so that the view stays valid while `storage` lives.
RadianceView withoutLights(RadianceView map, const PointLights& lights, RadianceImage& storage);

}  // namespace glint
