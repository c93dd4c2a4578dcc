#include "lighting/equirect.h"

#include "lighting_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace glint {
namespace {

TEST(Equirect, TexelDirectionRoundTrips) {
    constexpr int kWidth = 64;
    constexpr int kHeight = 32;
    double worstUv = 0.0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec2 uv((static_cast<float>(x) + 0.5f) / kWidth, (static_cast<float>(y) + 0.5f) / kHeight);
            const glm::vec3 d = equirect::directionFromUv(uv);
            const glm::vec2 back = equirect::uvFromDirection(d);
            worstUv = std::max({worstUv, std::abs(static_cast<double>(back.x - uv.x)), std::abs(static_cast<double>(back.y - uv.y))});
            EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
        }
    }
    // Reached: 6.0e-8, one float step of u in [0.5, 1).
    std::printf("texel -> direction -> uv: max |uv error| = %.2g (bound 2e-7)\n", worstUv);
    EXPECT_LT(worstUv, 2e-7);
}

TEST(Equirect, SolidAnglesSumToFourPi) {
    for (auto [width, height] : {std::pair{64, 32}, std::pair{256, 128}, std::pair{1024, 512}, std::pair{10, 7}}) {
        double total = 0.0;
        for (int y = 0; y < height; ++y) total += equirect::texelSolidAngle(y, width, height) * width;
        const double relative = std::abs(total - 4.0 * reference::kPi) / (4.0 * reference::kPi);
        // Reached: 2.8e-16 (double rounding).
        std::printf("%dx%d: sum of texel solid angles vs 4 pi: relative error %.2g (bound 1e-15)\n", width, height, relative);
        EXPECT_LT(relative, 1e-15);

        const equirect::Tables tables = equirect::Tables::build(width, height);
        double tableTotal = 0.0;
        for (float solidAngle : tables.rowSolidAngles) tableTotal += static_cast<double>(solidAngle) * width;
        EXPECT_NEAR(tableTotal, 4.0 * reference::kPi, 4.0 * reference::kPi * 1e-6);
        EXPECT_EQ(tables.texelDirections.size(), static_cast<std::size_t>(width * height));
    }
}

TEST(Equirect, AxesSitWhereTheConventionPutsThem) {
    // Row 0 is +y, the centre column is -z, u grows toward +x (CONVENTIONS.md).
    const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-6f; };
    EXPECT_TRUE(near(equirect::directionFromUv({0.3f, 0.0f}), {0, 1, 0}));
    EXPECT_TRUE(near(equirect::directionFromUv({0.3f, 1.0f}), {0, -1, 0}));
    EXPECT_TRUE(near(equirect::directionFromUv({0.5f, 0.5f}), {0, 0, -1}));
    EXPECT_TRUE(near(equirect::directionFromUv({0.75f, 0.5f}), {1, 0, 0}));
    EXPECT_TRUE(near(equirect::directionFromUv({0.25f, 0.5f}), {-1, 0, 0}));
    EXPECT_TRUE(near(equirect::directionFromUv({0.0f, 0.5f}), {0, 0, 1}));
    EXPECT_NEAR(equirect::uvFromDirection({1, 0, 0}).x, 0.75f, 1e-6f);
    EXPECT_NEAR(equirect::uvFromDirection({0, 0, -1}).x, 0.5f, 1e-6f);
    EXPECT_NEAR(equirect::uvFromDirection({0, 1, 0}).y, 0.0f, 1e-6f);
    EXPECT_NEAR(equirect::uvFromDirection({0, 0, 1}).x, 0.0f, 1e-6f);  // u wraps into [0, 1)
}

TEST(Equirect, BilinearWrapsInUAndClampsInV) {
    RadianceImage map(4, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) map.at(x, y) = glm::vec3(static_cast<float>(x), static_cast<float>(y), 0.0f);
    }
    // u = 0 lies halfway between the last and the first column: the wrap averages 3 and 0.
    const glm::vec3 seam = equirect::sampleBilinear(map.view(), equirect::directionFromUv({0.0f, 0.25f}));
    EXPECT_NEAR(seam.x, 1.5f, 1e-5f);
    // Above the first row centre v clamps to row 0.
    const glm::vec3 top = equirect::sampleBilinear(map.view(), equirect::directionFromUv({0.375f, 0.05f}));
    EXPECT_NEAR(top.x, 1.0f, 1e-4f);
    EXPECT_NEAR(top.y, 0.0f, 1e-6f);
}

// The integral of radiance over the sphere, sum L dOmega.
glm::dvec3 sphereIntegral(RadianceView map) {
    glm::dvec3 sum(0.0);
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) sum += glm::dvec3(map.at(x, y)) * reference::texelSolidAngle(y, map.width(), map.height());
    }
    return sum;
}

TEST(Equirect, ShrinkingKeepsTheSphereIntegral) {
    RadianceImage source(96, 48);
    for (int y = 0; y < source.height(); ++y) {
        for (int x = 0; x < source.width(); ++x) {
            source.at(x, y) = glm::vec3(1.0f + static_cast<float>((x * 7 + y * 13) % 17), static_cast<float>(y), static_cast<float>(x));
        }
    }
    const glm::dvec3 expected = sphereIntegral(source.view());
    // Integer (2x, 4x) and non-integer (96 / 40 = 2.4) factors.
    for (auto [width, height] : {std::pair{48, 24}, std::pair{24, 12}, std::pair{40, 20}, std::pair{7, 5}}) {
        RadianceImage shrunk(width, height);
        equirect::resample(source.view(), shrunk.view());
        const glm::dvec3 actual = sphereIntegral(shrunk.view());
        double worst = 0.0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(actual[c] - expected[c]) / expected[c]);
        // Reached: 1.1e-8 to 5.2e-8 (7x5).
        std::printf("96x48 -> %dx%d: sphere integral relative error %.2g (bound 1.6e-7)\n", width, height, worst);
        EXPECT_LT(worst, 1.6e-7);
    }
}

TEST(Equirect, ResampleKeepsAConstantMapConstant) {
    RadianceImage source(40, 20, glm::vec3(0.5f, 2.0f, 3000.0f));
    for (auto [width, height] : {std::pair{80, 40}, std::pair{16, 8}, std::pair{33, 17}, std::pair{40, 20}}) {
        RadianceImage out(width, height);
        equirect::resample(source.view(), out.view());
        double worst = 0.0;
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) worst = std::max(worst, static_cast<double>(glm::length(out.at(x, y) - source.at(0, 0))) / 3000.0);
        }
        // Reached: 0, except 8.1e-8 for 33x17, whose overlaps are not whole texels.
        std::printf("constant 40x20 -> %dx%d: max relative deviation %.2g (bound 2.5e-7)\n", width, height, worst);
        EXPECT_LT(worst, 2.5e-7);
    }
}

}  // namespace
}  // namespace glint
