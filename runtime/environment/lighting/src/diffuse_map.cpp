#include "lighting/diffuse_map.h"

#include "lighting/equirect.h"
#include "zonal_filter.h"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <numbers>

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

void convolveDiffuse(const EquirectSpectrum& residual, const PointLights& lights, MutableRadianceView diffuse) {
    applyZonalFilter(residual, lights, ZonalKernel::clampedCosine(), diffuse);
}

void convolveDiffuse(RadianceView source, MutableRadianceView diffuse) {
    const PointLights lights = takePointLights(source);
    RadianceImage residual;
    EquirectSpectrum spectrum;
    computeSpectrum(withoutLights(source, lights, residual), spectrum);
    convolveDiffuse(spectrum, lights, diffuse);
}

void diffuseFromSh9(const SphericalHarmonics9& sh9, MutableRadianceView diffuse) {
    const equirect::Tables tables = equirect::Tables::build(diffuse.width(), diffuse.height());
    const float inversePi = static_cast<float>(1.0 / kPi);
    for (int y = 0; y < diffuse.height(); ++y) {
        glm::vec3* row = diffuse.row(y);
        const glm::vec3* directions = tables.texelDirections.data() + static_cast<std::ptrdiff_t>(y) * diffuse.width();
        for (int x = 0; x < diffuse.width(); ++x) {
            row[x] = glm::max(sh9.irradiance(directions[x]) * inversePi, glm::vec3(0.0f));
        }
    }
}

// Thesis section 4.2. The 8x8 resize uses the solid-angle box filter (CONVENTIONS.md: no plain texel counts);
// the 2x2 box covers texels (x-1 .. x, y-1 .. y) as OpenCV's blur with its default anchor does, which shifts the
// result by half a coarse texel, as in the seed. The stretch back is bilinear in the equirect layout.
void seedApproxDiffuse(RadianceView source, MutableRadianceView diffuse) {
    constexpr int kCoarse = 8;
    RadianceImage coarse(kCoarse, kCoarse);
    equirect::resample(source, coarse.view());
    RadianceImage blurred(kCoarse, kCoarse);
    for (int y = 0; y < kCoarse; ++y) {
        const int above = std::max(y - 1, 0);
        for (int x = 0; x < kCoarse; ++x) {
            const int left = (x + kCoarse - 1) % kCoarse;
            blurred.at(x, y) = 0.25f * (coarse.at(x, y) + coarse.at(left, y) + coarse.at(x, above) + coarse.at(left, above));
        }
    }
    const equirect::Tables tables = equirect::Tables::build(diffuse.width(), diffuse.height());
    for (int y = 0; y < diffuse.height(); ++y) {
        glm::vec3* row = diffuse.row(y);
        const glm::vec3* directions = tables.texelDirections.data() + static_cast<std::ptrdiff_t>(y) * diffuse.width();
        for (int x = 0; x < diffuse.width(); ++x) row[x] = equirect::sampleBilinear(blurred.view(), directions[x]);
    }
}

}  // namespace glint
