// Glint's lighting stages beside slow baselines in the same run, each pair from the same source texels. Ratios:
// divide the baseline's time by Glint's (docs/lighting.md lists the measured numbers).
#include "lighting/diffuse_map.h"
#include "lighting/environment_baker.h"
#include "lighting/equirect.h"
#include "lighting/specular_chain.h"
#include "lighting/studio_environment.h"
#include "lighting/lighting_reference.h"

#include <benchmark/benchmark.h>

namespace {

const glint::RadianceImage& studio(int width, int height) {
    static const glint::RadianceImage small = glint::makeStudioEnvironment(128, 64);
    static const glint::RadianceImage mirror = glint::makeStudioEnvironment(256, 128);
    static const glint::RadianceImage large = glint::makeStudioEnvironment(1024, 512);
    if (width == 128 && height == 64) return small;
    if (width == 256 && height == 128) return mirror;
    return large;
}

void DiffuseConvolution64x32From128x64(benchmark::State& state) {
    glint::RadianceImage diffuse(64, 32);
    for (auto _ : state) {
        glint::convolveDiffuse(studio(128, 64).view(), diffuse.view());
        benchmark::DoNotOptimize(diffuse.data());
    }
}
BENCHMARK(DiffuseConvolution64x32From128x64)->Unit(benchmark::kMillisecond);

// What the baker runs: the 256x128 copy of the environment.
void DiffuseConvolution64x32From256x128(benchmark::State& state) {
    glint::RadianceImage diffuse(64, 32);
    for (auto _ : state) {
        glint::convolveDiffuse(studio(256, 128).view(), diffuse.view());
        benchmark::DoNotOptimize(diffuse.data());
    }
}
BENCHMARK(DiffuseConvolution64x32From256x128)->Unit(benchmark::kMillisecond);

// The baseline for the 128x64 source: every output texel sums every source texel, double precision
// (tests/lighting/lighting_reference.h).
void DiffuseBruteForce64x32From128x64(benchmark::State& state) {
    glint::RadianceImage diffuse(64, 32);
    for (auto _ : state) {
        glint::reference::diffuse(studio(128, 64).view(), diffuse.view());
        benchmark::DoNotOptimize(diffuse.data());
    }
}
BENCHMARK(DiffuseBruteForce64x32From128x64)->Unit(benchmark::kMillisecond);

void SpecularChain5LevelsFrom256x128(benchmark::State& state) {
    for (auto _ : state) {
        std::vector<glint::RadianceImage> chain = glint::buildSpecularChain(studio(256, 128).view(), 5);
        benchmark::DoNotOptimize(chain.data());
    }
}
BENCHMARK(SpecularChain5LevelsFrom256x128)->Unit(benchmark::kMillisecond);

// One level, roughness 0.5 (64x32), from the same 256x128 source on both sides: Glint's prefilterGgx (the
// source's spectrum included) and the baseline, brute-force GGX summing every source texel for every output
// texel in double precision (tests/lighting/lighting_reference.h).
void SpecularLevel2From256x128(benchmark::State& state) {
    glint::RadianceImage level(64, 32);
    for (auto _ : state) {
        glint::prefilterGgx(studio(256, 128).view(), 0.5f, level.view());
        benchmark::DoNotOptimize(level.data());
    }
}
BENCHMARK(SpecularLevel2From256x128)->Unit(benchmark::kMillisecond);

void SpecularBruteForceLevel2From256x128(benchmark::State& state) {
    glint::RadianceImage level(64, 32);
    for (auto _ : state) {
        glint::reference::ggx(studio(256, 128).view(), 0.5, level.view());
        benchmark::DoNotOptimize(level.data());
    }
}
BENCHMARK(SpecularBruteForceLevel2From256x128)->Unit(benchmark::kMillisecond);

void BakeEnvironment1024x512(benchmark::State& state) {
    for (auto _ : state) {
        glint::EnvironmentMaps maps = glint::bakeEnvironment(studio(1024, 512).view(), glint::BakeSettings{}, glint::Orientation());
        benchmark::DoNotOptimize(maps.diffuse.data());
    }
}
BENCHMARK(BakeEnvironment1024x512)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
