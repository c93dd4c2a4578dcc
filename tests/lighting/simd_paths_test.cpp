// The filters' wide (AVX2) and baseline copies (lighting/simd.h) are one source compiled twice, with the same
// operations per lane: they must give the same bits. On a machine without AVX2 both runs take the baseline.
// The whole suite also runs again with GLINT_SIMD=default (tests/lighting/CMakeLists.txt), so every accuracy
// bound holds for the baseline as well.
#include "lighting/diffuse_map.h"
#include "lighting/equirect_spectrum.h"
#include "lighting/simd.h"
#include "lighting/src/specular_chain.h"
#include "test_probes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace glint {
namespace {

struct Bake {
    EquirectSpectrum spectrum;
    std::vector<RadianceImage> chain;
    RadianceImage diffuse{64, 32};
};

Bake bake(const RadianceImage& probe, bool baseline) {
    simd::forceBaseline(baseline);
    Bake out;
    computeSpectrum(probe.view(), out.spectrum);
    out.chain = buildSpecularChain(probe.view(), out.spectrum, PointLights{}, 5);
    convolveDiffuse(out.spectrum, PointLights{}, out.diffuse.view());
    simd::forceBaseline(false);
    return out;
}

bool sameBits(const RadianceImage& a, const RadianceImage& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), sizeof(glm::vec3) * static_cast<std::size_t>(a.width()) * a.height()) == 0;
}

TEST(LightingSimd, WideAndBaselineFiltersGiveTheSameBits) {
    std::printf("wide path %s on this machine\n", simd::wide() ? "runs" : "does not run");
    for (const testing::Probe& probe : testing::kProbes) {
        const RadianceImage source = testing::loadProbe(probe);
        const Bake wide = bake(source, false), baseline = bake(source, true);
        // The layouts differ (blocks of 8 or 4 frequencies); every harmonic is compared.
        const EquirectSpectrum& a = wide.spectrum;
        const EquirectSpectrum& b = baseline.spectrum;
        ASSERT_EQ(a.width, b.width);
        ASSERT_EQ(a.height, b.height);
        int differing = 0;
        for (int row = 0; row < a.height; ++row)
            for (int c = 0; c < 3; ++c)
                for (int m = 0; m < a.frequencies(); ++m) differing += a.harmonic(m, c, row) != b.harmonic(m, c, row) ? 1 : 0;
        EXPECT_EQ(differing, 0) << probe.name << ": spectrum";
        ASSERT_EQ(wide.chain.size(), baseline.chain.size());
        for (std::size_t k = 0; k < wide.chain.size(); ++k) EXPECT_TRUE(sameBits(wide.chain[k], baseline.chain[k])) << probe.name << ": level " << k;
        EXPECT_TRUE(sameBits(wide.diffuse, baseline.diffuse)) << probe.name << ": diffuse";
    }
}

}  // namespace
}  // namespace glint
