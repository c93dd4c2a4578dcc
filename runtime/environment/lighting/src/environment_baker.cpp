#include "lighting/environment_baker.h"

#include "lighting/diffuse_map.h"
#include "lighting/equirect.h"
#include "lighting/point_lights.h"
#include "sh9.h"
#include "specular_chain.h"

#include <algorithm>
#include <utility>
#include <atomic>

namespace glint {
namespace {

std::atomic<std::uint64_t> bakeCounter{0};

// The diffuse convolution integrates every texel of a map this wide (height half of it). Measured against the
// cosine integral over the 1024x512 probes (docs/lighting.md): 256 wide stays under 1.5% per texel, 128 wide
// reaches 9% on the studio probe, whose lamps sit near the terminator of some normals.
constexpr int kDiffuseSourceWidth = 256;

}  // namespace

EnvironmentMaps bakeEnvironment(RadianceView equirect, const BakeSettings& settings, Orientation capturedAt) {
    EnvironmentMaps maps;
    const int reflectionWidth = std::max(2, settings.reflectionWidth);
    RadianceImage mirror(reflectionWidth, reflectionWidth / 2);
    equirect::resample(equirect, mirror.view());

    // The environment's brightest texels are taken out at its own resolution and summed exactly by every filter;
    // the filters read the rest through copies of the mirror's size.
    const PointLights lights = takePointLights(equirect);

    // One longitude transform of the mirror without the lights (or its copy, when wider) serves the chain, SH9
    // and, when it is the diffuse source too (the defaults), the diffuse map. Per thread, so that its 400 KB are
    // allocated once.
    thread_local EquirectSpectrum mirrorSpectrum;
    if (lights.empty()) {
        specularSourceSpectrum(mirror.view(), mirrorSpectrum);
    } else {
        RadianceImage residualMirror = mirror;
        equirect::resampleWithout(equirect, lights.texels, residualMirror.view());
        specularSourceSpectrum(residualMirror.view(), mirrorSpectrum);
    }
    maps.specular = buildSpecularChain(std::move(mirror), mirrorSpectrum, lights, settings.specularLevels);
    const RadianceView mirrorView = maps.specular.front().view();
    maps.sh9 = projectSh9(mirrorSpectrum, lights);

    const int diffuseWidth = std::max(2, settings.diffuseWidth);
    maps.diffuse = RadianceImage(diffuseWidth, diffuseWidth / 2);
    maps.diffuseMethod = settings.diffuseMethod;
    switch (settings.diffuseMethod) {
        case DiffuseMethod::Convolution: {
            // The input itself when it is small, else a kDiffuseSourceWidth copy: the mirror's texels when it is one.
            const bool smallInput = equirect.width() <= kDiffuseSourceWidth;
            const int sourceWidth = smallInput ? equirect.width() : kDiffuseSourceWidth;
            const int sourceHeight = smallInput ? equirect.height() : kDiffuseSourceWidth / 2;
            if (mirrorSpectrum.width == sourceWidth && mirrorSpectrum.height == sourceHeight) {
                convolveDiffuse(mirrorSpectrum, lights, maps.diffuse.view());
            } else {
                RadianceImage resized(sourceWidth, sourceHeight);
                resampleWithoutLights(equirect, lights, resized.view());
                EquirectSpectrum spectrum;
                computeSpectrum(resized.view(), spectrum);
                convolveDiffuse(spectrum, lights, maps.diffuse.view());
            }
            break;
        }
        case DiffuseMethod::Sh9: diffuseFromSh9(maps.sh9, maps.diffuse.view()); break;
        case DiffuseMethod::SeedApprox: seedApproxDiffuse(mirrorView, maps.diffuse.view()); break;
    }
    maps.capturedAt = capturedAt;
    maps.generation = bakeCounter.fetch_add(1, std::memory_order_relaxed) + 1;
    return maps;
}

}  // namespace glint
