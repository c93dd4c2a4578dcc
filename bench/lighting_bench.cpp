// Glint's lighting stages beside slow baselines in the same run, each pair from the same source texels. Ratios:
// divide the baseline's time by Glint's (docs/lighting.md lists the measured numbers).
#include "lighting/diffuse_map.h"
#include "lighting/environment_baker.h"
#include "lighting/equirect.h"
#include "lighting/src/lane_fft.h"
#include "lighting/src/specular_chain.h"
#include "lighting/studio_environment.h"
#include "lighting/lighting_reference.h"
#include "lighting/sun_environment.h"

#include <benchmark/benchmark.h>

#if GLINT_HAVE_FFTW
#include <fftw3.h>
#endif

#include <algorithm>
#include <random>
#include <vector>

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

// A bake with bright texels taken out (point_lights.h) beside one without: the 1024x512 sky of the sun tests with
// its 0.5-degree sun carrying 80% of the energy at 10 degrees (6 lights), and the same sky without it (none).
void BakeSky1024x512(benchmark::State& state) {
    static const glint::RadianceImage sky = glint::testing::makeSky(1024, 512);
    static const glint::RadianceImage withSun = glint::testing::makeSunSky({10.0, 0.8}, 1024, 512);
    const glint::RadianceImage& map = state.range(0) ? withSun : sky;
    for (auto _ : state) {
        glint::EnvironmentMaps maps = glint::bakeEnvironment(map.view(), glint::BakeSettings{}, glint::Orientation());
        benchmark::DoNotOptimize(maps.diffuse.data());
    }
}
BENCHMARK(BakeSky1024x512)->ArgName("sun")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The lane FFT beside FFTW (docs/architecture.md, "Parts of our own"), at the sizes and lane counts the filters
// call it with: equirect widths 16..2048, 48 lanes (computeSpectrum's blocks) and 3 width / 4 lanes (the zonal
// filter's inverse of a width x width/2 level). Each iteration copies the same random signal in, as the callers
// gather theirs, and transforms it forward in place.
struct LaneSignal {
    int size = 0, lanes = 0;
    std::vector<float> re, im;
};

LaneSignal randomSignal(const benchmark::State& state) {
    LaneSignal signal{static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), {}, {}};
    signal.re.resize(static_cast<std::size_t>(signal.size) * static_cast<std::size_t>(signal.lanes));
    signal.im.resize(signal.re.size());
    std::mt19937 random(7);
    std::uniform_real_distribution<float> radiance(0.0f, 4.0f);
    for (float& value : signal.re) value = radiance(random);
    for (float& value : signal.im) value = radiance(random);
    return signal;
}

void FilterFftSizes(benchmark::internal::Benchmark* benchmark) {
    for (int size = 16; size <= 2048; size *= 2) {
        benchmark->Args({size, 48});
        if (3 * size / 4 != 48) benchmark->Args({size, 3 * size / 4});
    }
}

void LaneFftForward(benchmark::State& state) {
    const LaneSignal signal = randomSignal(state);
    const glint::LaneFft fft(signal.size);
    std::vector<float> re(signal.re.size()), im(signal.im.size());
    for (auto _ : state) {
        std::copy(signal.re.begin(), signal.re.end(), re.begin());
        std::copy(signal.im.begin(), signal.im.end(), im.begin());
        fft.forward(re.data(), im.data(), signal.lanes);
        benchmark::DoNotOptimize(re.data());
    }
}
BENCHMARK(LaneFftForward)->Apply(FilterFftSizes)->Unit(benchmark::kMicrosecond);

#if GLINT_HAVE_FFTW
// FFTW 3 in single precision over the same layout: a split-complex guru plan of `lanes` transforms of stride
// `lanes`, one element apart, planned with FFTW_MEASURE before the timing; one thread.
void FftwForward(benchmark::State& state) {
    const LaneSignal signal = randomSignal(state);
    float* re = fftwf_alloc_real(signal.re.size());
    float* im = fftwf_alloc_real(signal.im.size());
    fftw_iodim transform{signal.size, signal.lanes, signal.lanes}, lanes{signal.lanes, 1, 1};
    const fftwf_plan plan = fftwf_plan_guru_split_dft(1, &transform, 1, &lanes, re, im, re, im, FFTW_MEASURE);
    for (auto _ : state) {
        std::copy(signal.re.begin(), signal.re.end(), re);
        std::copy(signal.im.begin(), signal.im.end(), im);
        fftwf_execute(plan);
        benchmark::DoNotOptimize(re);
    }
    fftwf_destroy_plan(plan);
    fftwf_free(re);
    fftwf_free(im);
}
BENCHMARK(FftwForward)->Apply(FilterFftSizes)->Unit(benchmark::kMicrosecond);

// FFTW in the layout it is fastest in: the same signals as interleaved complex numbers, each signal contiguous
// (what the callers would have to gather instead of lanes), planned with FFTW_MEASURE.
void FftwContiguousForward(benchmark::State& state) {
    const LaneSignal signal = randomSignal(state);
    std::vector<float> interleaved(2 * signal.re.size());
    for (int l = 0; l < signal.lanes; ++l) {
        for (int k = 0; k < signal.size; ++k) {
            const std::size_t lane = static_cast<std::size_t>(k) * static_cast<std::size_t>(signal.lanes) + static_cast<std::size_t>(l);
            const std::size_t contiguous = static_cast<std::size_t>(l) * static_cast<std::size_t>(signal.size) + static_cast<std::size_t>(k);
            interleaved[2 * contiguous] = signal.re[lane];
            interleaved[2 * contiguous + 1] = signal.im[lane];
        }
    }
    fftwf_complex* data = fftwf_alloc_complex(signal.re.size());
    const int size = signal.size;
    const fftwf_plan plan =
        fftwf_plan_many_dft(1, &size, signal.lanes, data, nullptr, 1, size, data, nullptr, 1, size, FFTW_FORWARD, FFTW_MEASURE);
    for (auto _ : state) {
        std::copy(interleaved.begin(), interleaved.end(), &data[0][0]);
        fftwf_execute(plan);
        benchmark::DoNotOptimize(data);
    }
    fftwf_destroy_plan(plan);
    fftwf_free(data);
}
BENCHMARK(FftwContiguousForward)->Apply(FilterFftSizes)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

BENCHMARK_MAIN();
