#include "lighting/environment_baker.h"

#include "lighting/studio_environment.h"
#include "lighting_reference.h"
#include "reached_error.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

namespace glint {
namespace {

TEST(EnvironmentBaker, LevelAndMapSizesFollowTheSettings) {
    const RadianceImage studio = makeStudioEnvironment(512, 256);
    BakeSettings settings;
    settings.reflectionWidth = 128;
    settings.specularLevels = 4;
    settings.diffuseWidth = 32;
    const EnvironmentMaps maps = bakeEnvironment(studio.view(), settings, Orientation());
    ASSERT_EQ(maps.specular.size(), 4u);
    for (std::size_t k = 0; k < maps.specular.size(); ++k) {
        EXPECT_EQ(maps.specular[k].width(), 128 >> k);
        EXPECT_EQ(maps.specular[k].height(), 64 >> k);
    }
    EXPECT_EQ(&maps.reflection(), &maps.specular.front());
    EXPECT_EQ(maps.diffuse.width(), 32);
    EXPECT_EQ(maps.diffuse.height(), 16);
    EXPECT_EQ(maps.diffuseMethod, DiffuseMethod::Convolution);
}

TEST(EnvironmentBaker, GenerationIncreasesAndOrientationIsKept) {
    const RadianceImage studio = makeStudioEnvironment(128, 64);
    BakeSettings settings;
    settings.reflectionWidth = 64;
    const Orientation captured = Orientation::fromYawPitchRoll({30.0f, 10.0f, 0.0f});
    const EnvironmentMaps first = bakeEnvironment(studio.view(), settings, captured);
    const EnvironmentMaps second = bakeEnvironment(studio.view(), settings, Orientation());
    EXPECT_GT(second.generation, first.generation);
    EXPECT_GT(first.generation, 0u);
    EXPECT_FLOAT_EQ(first.capturedAt.deviceToWorld().w, captured.deviceToWorld().w);
    EXPECT_FLOAT_EQ(first.capturedAt.deviceToWorld().y, captured.deviceToWorld().y);
}

TEST(EnvironmentBaker, ConstantEnvironmentBakesToItsRadianceEverywhere) {
    const glm::vec3 radiance(0.2f, 1.0f, 5.0f);
    const RadianceImage constant(512, 256, radiance);
    // Reached diffuse error per method: convolution 3.3e-5 and SH9 3.2e-5 (the cosine lobe sampled at 256x128
    // texel centres), the seed's approximation 3.7e-7 (box averages); specular 3.8e-7 for every method.
    const std::pair<DiffuseMethod, double> methods[] = {
        {DiffuseMethod::Convolution, 3.3e-5}, {DiffuseMethod::Sh9, 3.2e-5}, {DiffuseMethod::SeedApprox, 3.7e-7}};
    const double specularBound = test::boundForReached(3.8e-7);
    for (const auto& [method, reachedDiffuseError] : methods) {
        BakeSettings settings;
        settings.diffuseMethod = method;
        const EnvironmentMaps maps = bakeEnvironment(constant.view(), settings, Orientation());
        const double diffuseError =
            reference::relativeError(maps.diffuse.view(), RadianceImage(maps.diffuse.width(), maps.diffuse.height(), radiance).view()).max;
        double specularError = 0.0;
        for (const RadianceImage& level : maps.specular) {
            specularError = std::max(specularError, reference::relativeError(level.view(), RadianceImage(level.width(), level.height(), radiance).view()).max);
        }
        const double diffuseBound = test::boundForReached(reachedDiffuseError, 1e-6);
        std::printf("constant L, method %d: diffuse max relative error %.2g (bound %.2g), specular %.2g (bound %.2g)\n",
                    static_cast<int>(method), diffuseError, diffuseBound, specularError, specularBound);
        EXPECT_LT(diffuseError, diffuseBound);
        EXPECT_LT(specularError, specularBound);
    }
}

}  // namespace
}  // namespace glint
