// What the bake does with a camera map of a scene with a sun: the merge's radiance scale (camera/hdr_merge.h)
// maps the rig's brightest well-exposed value to 1 and compresses everything above toward 1.5, so the sun
// arrives as a texel at most 1.5 and no texel is bright enough to be taken out as a light (point_lights.h) unless
// the map's mean is below 1.5 / 100. The bake is then the filters' exact sum over the camera map's own texels, as
// before the lights; what the compression removes from the sun is the camera's, and the test prints it.
#include "camera/hdr_merge.h"
#include "lighting/environment_baker.h"
#include "lighting/point_lights.h"
#include "reached_error.h"
#include "tests/lighting/lighting_reference.h"
#include "tests/lighting/sun_environment.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <span>

namespace glint {
namespace {

// The merge's scale with its defaults (Compress, white 1, ceiling 1.5), the brightest well-exposed value 1.
void scaleRadianceOf(RadianceImage& map) {
    camera::scaleRadiance(std::span<glm::vec3>(&map.at(0, 0), static_cast<std::size_t>(map.width()) * map.height()), 1.0f,
                          camera::RadianceScale{});
}

TEST(CameraMapBake, AClippedSunTakesNoLightsAndTheBakeIsExactOverTheMapsOwnTexels) {
    // The camera map's size; the sky's horizon (its brightest, 1.0) is the rig's brightest well-exposed value.
    constexpr int kWidth = 256, kHeight = 128;
    for (double fraction : {0.5, 0.95}) {
        const testing::SunSky sun{10.0, fraction};
        const RadianceImage scene = testing::makeSunSky(sun, kWidth, kHeight);
        RadianceImage camera = scene;
        scaleRadianceOf(camera);
        EXPECT_TRUE(takePointLights(camera.view()).empty()) << testing::describe(sun);

        const EnvironmentMaps maps = bakeEnvironment(camera.view(), BakeSettings{}, Orientation());
        RadianceImage overCamera(64, 32), overScene(64, 32);
        reference::diffuse(camera.view(), overCamera.view());
        reference::diffuse(scene.view(), overScene.view());
        const reference::RelativeError exact = reference::relativeError(maps.diffuse.view(), overCamera.view());
        const reference::RelativeError lost = reference::relativeError(maps.diffuse.view(), overScene.view());
        // Reached: 2.7e-6 (the zonal filter's dropped harmonics and float rounding).
        const double bound = test::boundForReached(2.7e-6, 1e-6);
        std::printf("%s through the radiance scale: diffuse vs brute force over the camera map's texels mean %.2g, "
                    "max %.2g (bound %.2g); vs the unclipped scene's (a finding: the camera's loss) %.1f%% / %.1f%%\n",
                    testing::describe(sun).c_str(), exact.mean, exact.max, bound, 100 * lost.mean, 100 * lost.max);
        EXPECT_LT(exact.max, bound) << testing::describe(sun);
    }
}

}  // namespace
}  // namespace glint
