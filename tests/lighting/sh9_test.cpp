#include "lighting/src/sh9.h"

#include "lighting/environment_baker.h"
#include "lighting/equirect.h"
#include "lighting_reference.h"
#include "reached_error.h"
#include "test_probes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iterator>

namespace glint {
namespace {

// R&H 2001 eq. 3 in double precision with trigonometry per texel: the reference for projectSh9.
std::array<double, 9> referenceBasis(glm::dvec3 d) {
    return {0.282095, 0.488603 * d.y, 0.488603 * d.z, 0.488603 * d.x, 1.092548 * d.x * d.y,
            1.092548 * d.y * d.z, 0.315392 * (3.0 * d.z * d.z - 1.0), 1.092548 * d.x * d.z, 0.546274 * (d.x * d.x - d.y * d.y)};
}

std::array<glm::dvec3, 9> referenceProjection(RadianceView map) {
    std::array<glm::dvec3, 9> sums{};
    const reference::Texels texels = reference::texelsOf(map);
    for (std::size_t i = 0; i < texels.directions.size(); ++i) {
        const std::array<double, 9> basis = referenceBasis(texels.directions[i]);
        for (std::size_t k = 0; k < 9; ++k) sums[k] += texels.radiance[i] * (basis[k] * texels.solidAngles[i]);
    }
    return sums;
}

TEST(Sh9, BasisFollowsRamamoorthiHanrahanOrder) {
    const glm::vec3 d = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    const std::array<float, 9> basis = sh9Basis(d);
    const std::array<double, 9> expected = referenceBasis(glm::dvec3(d));
    for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(basis[k], expected[k], 1e-6) << "coefficient " << k;
    // Y1-1 ~ y, Y10 ~ z, Y11 ~ x (CONVENTIONS.md).
    EXPECT_LT(basis[1], 0.0f);
    EXPECT_GT(basis[2], 0.0f);
    EXPECT_GT(basis[3], 0.0f);
}

TEST(Sh9, ProjectionMatchesDoublePrecisionReferenceOnProbes) {
    // Reached max |dL| / L00 per probe, in the order of testing::kProbes: a row's harmonics are read from its
    // mirrored pair's float sum and difference, the rows summed in double (docs/lighting.md). The design's ceiling
    // is 0.5%.
    constexpr double kReached[] = {1.6e-7, 3.8e-8, 4.7e-8};
    static_assert(std::size(kReached) == testing::kProbes.size());
    for (std::size_t p = 0; p < testing::kProbes.size(); ++p) {
        const testing::Probe& probe = testing::kProbes[p];
        const RadianceImage map = testing::loadProbe(probe);
        const SphericalHarmonics9 sh = projectSh9(map.view());
        const std::array<glm::dvec3, 9> expected = referenceProjection(map.view());
        double worst = 0.0;
        for (std::size_t k = 0; k < 9; ++k) {
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(sh.coefficients[k][c] - expected[k][c]) / std::abs(expected[0][c]));
            }
        }
        const double bound = test::boundForReached(kReached[p]);
        std::printf("%s: projectSh9 vs float64 reference, max |dL| / L00 = %.2g (bound %.2g)\n", probe.name, worst, bound);
        EXPECT_LT(worst, bound) << probe.name;
    }
}

TEST(Sh9, BakedCoefficientsKeepTheBrightTexelsTakenOut) {
    // The bake projects the map without its brightest texels through the spectrum and adds the texels' own
    // terms (point_lights.h): the same sum over every texel. The shipped probes have 22, 18 and 1 such texels.
    // Reached max |dL| / L00, in the order of testing::kProbes.
    constexpr double kReached[] = {2.0e-7, 7.3e-8, 4.6e-8};
    for (std::size_t p = 0; p < testing::kProbes.size(); ++p) {
        const testing::Probe& probe = testing::kProbes[p];
        const RadianceImage map = testing::loadProbe(probe);
        const SphericalHarmonics9 sh = bakeEnvironment(map.view(), BakeSettings{}, Orientation()).sh9;
        const std::array<glm::dvec3, 9> expected = referenceProjection(map.view());
        double worst = 0.0;
        for (std::size_t k = 0; k < 9; ++k) {
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(sh.coefficients[k][c] - expected[k][c]) / std::abs(expected[0][c]));
            }
        }
        const double bound = test::boundForReached(kReached[p]);
        std::printf("%s: baked SH9 vs float64 reference, max |dL| / L00 = %.2g (bound %.2g)\n", probe.name, worst, bound);
        EXPECT_LT(worst, bound) << probe.name;
    }
}

TEST(Sh9, ConstantEnvironmentGivesPiTimesRadiance) {
    const RadianceImage map(256, 128, glm::vec3(2.0f));
    const SphericalHarmonics9 sh = projectSh9(map.view());
    // L00 = L * 0.282095 * 4 pi; every other coefficient integrates to zero, up to the texel-centre (midpoint)
    // rule, whose error for the quadratic band falls with the square of the row count.
    const double l00 = 2.0 * 0.282095 * 4.0 * reference::kPi;
    EXPECT_NEAR(sh.coefficients[0].r, l00, l00 * 1e-6);
    double worstBand = 0.0;
    for (std::size_t k = 1; k < 9; ++k) worstBand = std::max(worstBand, std::abs(static_cast<double>(sh.coefficients[k].r)) / l00);
    // E = pi L for any normal; R&H's c4 = 0.886227 = sqrt(pi) / 2 is the rounded constant behind it.
    double worstIrradiance = 0.0;
    for (glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 1, 1))}) {
        worstIrradiance = std::max(worstIrradiance, std::abs(sh.irradiance(n).r - reference::kPi * 2.0) / (reference::kPi * 2.0));
    }
    std::printf("constant environment 256x128: max |L_lm| / L00 for l > 0 = %.2g (bound 1e-4), irradiance vs pi L %.2g (bound 1e-4)\n",
                worstBand, worstIrradiance);
    EXPECT_LT(worstBand, 1e-4);
    EXPECT_LT(worstIrradiance, 1e-4);
}

TEST(Sh9, IrradianceErrorOnProbesIsReportedAsAFinding) {
    // Not a pass/fail bound: SH9 is the smooth approximation CONVENTIONS.md warns about. The numbers go into
    // docs/lighting.md.
    for (const testing::Probe& probe : testing::kProbes) {
        const RadianceImage map = testing::loadProbe(probe);
        const SphericalHarmonics9 sh = projectSh9(map.view());
        RadianceImage expected(64, 32);
        reference::diffuse(map.view(), expected.view());
        RadianceImage fromSh(64, 32);
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 64; ++x) {
                const glm::vec3 n(reference::texelDirection(x, y, 64, 32));
                fromSh.at(x, y) = sh.irradiance(n) / static_cast<float>(reference::kPi);
            }
        }
        const reference::RelativeError error = reference::relativeError(fromSh.view(), expected.view());
        std::printf("finding, %s: SH9 irradiance vs brute force, mean %.1f%%, max %.1f%% at texel (%d, %d)\n", probe.name,
                    100.0 * error.mean, 100.0 * error.max, error.worstX, error.worstY);
        RecordProperty(std::string(probe.name) + "_sh9_mean_relative_error", std::to_string(error.mean));
        RecordProperty(std::string(probe.name) + "_sh9_max_relative_error", std::to_string(error.max));
    }
}

}  // namespace
}  // namespace glint
