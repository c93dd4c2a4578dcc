#include "specular_chain.h"

#include "lighting/equirect.h"
#include "zonal_filter.h"

#include <algorithm>
#include <utility>

namespace glint {

void prefilterGgx(RadianceView source, float roughness, MutableRadianceView destination) {
    if (destination.empty()) return;
    if (roughness <= 0.0f || source.empty()) {
        equirect::resample(source, destination);
        return;
    }
    const PointLights lights = takePointLights(source);
    RadianceImage residual;
    EquirectSpectrum spectrum;
    computeSpectrum(withoutLights(source, lights, residual), spectrum);
    applyZonalFilter(spectrum, lights, ZonalKernel::ggx(roughness), destination);
}

void specularSourceSpectrum(RadianceView residual, EquirectSpectrum& out) {
    if (residual.width() <= kMaxSpecularSourceWidth) {
        computeSpectrum(residual, out);
        return;
    }
    RadianceImage copy(kMaxSpecularSourceWidth, std::max(1, residual.height() * kMaxSpecularSourceWidth / residual.width()));
    equirect::resample(residual, copy.view());
    computeSpectrum(copy.view(), out);
}

std::vector<RadianceImage> buildSpecularChain(RadianceImage mirror, const EquirectSpectrum& residual,
                                              const PointLights& lights, int levels) {
    std::vector<RadianceImage> chain;
    levels = std::max(levels, 1);
    const int width = mirror.width(), height = mirror.height();
    chain.push_back(std::move(mirror));
    if (levels == 1 || width == 0 || height == 0) return chain;
    // Every level from the full-resolution source, never from the previous level: GGX of GGX is not GGX.
    for (int k = 1; k < levels; ++k) {
        RadianceImage level(std::max(1, width >> k), std::max(1, height >> k));
        applyZonalFilter(residual, lights, ZonalKernel::ggx(static_cast<double>(k) / (levels - 1)), level.view());
        chain.push_back(std::move(level));
    }
    return chain;
}

std::vector<RadianceImage> buildSpecularChain(RadianceView mirror, const EquirectSpectrum& residual,
                                              const PointLights& lights, int levels) {
    RadianceImage level0(mirror.width(), mirror.height());
    for (int y = 0; y < mirror.height(); ++y) std::copy_n(mirror.row(y), mirror.width(), &level0.at(0, y));
    return buildSpecularChain(std::move(level0), residual, lights, levels);
}

std::vector<RadianceImage> buildSpecularChain(RadianceView mirror, int levels) {
    const PointLights lights = takePointLights(mirror);
    RadianceImage residual;
    EquirectSpectrum spectrum;
    specularSourceSpectrum(withoutLights(mirror, lights, residual), spectrum);
    return buildSpecularChain(mirror, spectrum, lights, levels);
}

}  // namespace glint
