#include "lighting/environment_baker.h"

#include "lighting/diffuse_map.h"
#include "lighting/equirect.h"
#include "lighting/sh9.h"
#include "lighting/specular_chain.h"

#include <algorithm>
#include <atomic>

namespace glint {
namespace {

std::atomic<std::uint64_t> bakeCounter{0};

}  // namespace

EnvironmentMaps bakeEnvironment(RadianceView equirect, const BakeSettings& settings, Orientation capturedAt) {
    EnvironmentMaps maps;
    const int reflectionWidth = std::max(2, settings.reflectionWidth);
    RadianceImage mirror(reflectionWidth, reflectionWidth / 2);
    equirect::resample(equirect, mirror.view());

    maps.specular = buildSpecularChain(mirror.view(), settings.specularLevels);
    maps.sh9 = projectSh9(mirror.view());

    const int diffuseWidth = std::max(2, settings.diffuseWidth);
    maps.diffuse = RadianceImage(diffuseWidth, diffuseWidth / 2);
    maps.diffuseMethod = settings.diffuseMethod;
    switch (settings.diffuseMethod) {
        case DiffuseMethod::Convolution: convolveDiffuse(mirror.view(), maps.diffuse.view()); break;
        case DiffuseMethod::Sh9: diffuseFromSh9(maps.sh9, maps.diffuse.view()); break;
        case DiffuseMethod::SeedApprox: seedApproxDiffuse(mirror.view(), maps.diffuse.view()); break;
    }
    maps.capturedAt = capturedAt;
    maps.generation = bakeCounter.fetch_add(1, std::memory_order_relaxed) + 1;
    return maps;
}

}  // namespace glint
