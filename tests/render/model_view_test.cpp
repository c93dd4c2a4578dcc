// How a <model> is framed in its rectangle (render/model_view.h), without GL: whatever the rectangle's shape and
// the model's turn, its bounding sphere is inside the view, fills it in the narrower direction and faces the
// camera the right way round.
#include "render/src/model_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {
namespace {

struct Extent {
    float x = 0.0f, y = 0.0f;  // largest |NDC| reached
    bool inDepth = true;       // every point between the near and far planes
};

// Where the points of the sphere (centre, radius) land in normalised device coordinates.
Extent projectSphere(const ModelView& view, glm::vec3 centre, float radius) {
    Extent extent;
    constexpr int kSteps = 48;
    for (int i = 0; i <= kSteps; ++i) {
        const float theta = 3.14159265f * static_cast<float>(i) / kSteps;
        for (int j = 0; j < 2 * kSteps; ++j) {
            const float phi = 3.14159265f * static_cast<float>(j) / kSteps;
            const glm::vec3 onSphere = centre + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                                                   std::sin(theta) * std::sin(phi));
            const glm::vec4 clip = view.worldToClip * view.objectToWorld * glm::vec4(onSphere, 1.0f);
            const glm::vec3 ndc = glm::vec3(clip) / clip.w;
            extent.x = std::max(extent.x, std::abs(ndc.x));
            extent.y = std::max(extent.y, std::abs(ndc.y));
            extent.inDepth = extent.inDepth && clip.w > 0.0f && std::abs(ndc.z) <= 1.0f;
        }
    }
    return extent;
}

TEST(ModelView, TheBoundingSphereFillsTheNarrowerDirectionAndStaysInside) {
    const glm::vec3 centre(3.0f, -1.0f, 2.0f);  // an OBJ's own units, off the origin
    const float radius = 40.0f;
    for (const float aspect : {0.4f, 1.0f, 2.5f}) {
        for (const float yaw : {0.0f, 35.0f, 180.0f}) {
            const Extent e = projectSphere(modelView(centre, radius, aspect, yaw, 20.0f), centre, radius);
            std::printf("aspect %.1f yaw %.0f: |ndc| x %.3f y %.3f\n", aspect, yaw, e.x, e.y);
            EXPECT_LE(e.x, 1.0f);
            EXPECT_LE(e.y, 1.0f);
            EXPECT_TRUE(e.inDepth) << "part of the model is cut by the near or far plane";
            EXPECT_GT(aspect < 1.0f ? e.x : e.y, 0.9f) << "the model does not fill its rectangle";
        }
    }
}

TEST(ModelView, NormalsTurnWithTheModelAndTheCameraLooksDownMinusZ) {
    const ModelView still = modelView(glm::vec3(0.0f), 1.0f, 1.0f, 0.0f, 0.0f);
    EXPECT_GT(still.cameraPosition.z, 1.0f) << "the camera is on +z, outside the unit sphere";
    const glm::vec4 front = still.worldToClip * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
    const glm::vec4 back = still.worldToClip * glm::vec4(0.0f, 0.0f, -1.0f, 1.0f);
    EXPECT_LT(front.z / front.w, back.z / back.w) << "the side facing the camera is nearer";

    const ModelView turned = modelView(glm::vec3(0.0f), 1.0f, 1.0f, 90.0f, 0.0f);
    const glm::vec3 normal = turned.normalToWorld * glm::vec3(1.0f, 0.0f, 0.0f);
    EXPECT_NEAR(normal.x, 0.0f, 1e-6f);
    EXPECT_NEAR(std::abs(normal.z), 1.0f, 1e-6f) << "a quarter turn of yaw takes +x to the camera's axis";
}

}  // namespace
}  // namespace glint
