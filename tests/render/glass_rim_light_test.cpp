// Liquid glass's rim light comes from the room: its Fresnel highlight is the environment's specular map read along
// each pixel's reflection vector, so turning the device moves it. A round lensing drop under a room that is dark
// but for one bright lamp: the highlight's centroid, drawn at two orientations, against where the C++ reference
// (the lens's normal, reflect(), the specular chain through the orientation's lookup rotation) places it.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "lighting/equirect.h"
#include "render/src/glass_lens.h"
#include "render/src/shading_reference.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {
namespace {

constexpr int kSize = 200;
constexpr float kViewerDistance = 500.0f;
constexpr float kThickness = 40.0f, kRoughness = 0.05f, kRadius = 80.0f;

const std::string kMarkup =
    "<ui width=\"200\" height=\"200\" viewer-distance=\"500\" dither=\"false\" bloom=\"0\" legibility-guard=\"false\" "
    "background=\"#000\">\n  <lighting tone-mapping=\"clamp\"/>\n"
    "  <materials><material name=\"drop\" extends=\"liquid-glass\" frost=\"0\" dispersion=\"0\" roughness=\"0.05\" "
    "thickness=\"40\"/></materials>\n"
    "  <stack width=\"fill\" height=\"fill\" align=\"center\">\n"
    "    <glass-panel material=\"drop\" width=\"160\" height=\"160\" corner-radius=\"80\"/>\n  </stack>\n</ui>\n";

// Black but for a lamp 12 degrees across, 50 degrees to the right of the viewer's line of sight, a little above it.
RadianceImage lampRoom() {
    const glm::vec3 lamp = glm::normalize(glm::vec3(std::sin(glm::radians(50.0f)), 0.15f, std::cos(glm::radians(50.0f))));
    RadianceImage image(256, 128);
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const glm::vec2 uv((static_cast<float>(x) + 0.5f) / 256.0f, (static_cast<float>(y) + 0.5f) / 128.0f);
            const bool inLamp = glm::dot(equirect::directionFromUv(uv), lamp) > std::cos(glm::radians(6.0f));
            image.at(x, y) = glm::vec3(inLamp ? 0.9f : 0.0f);
        }
    }
    return image;
}

struct Highlight {
    glm::vec2 drawn{0.0f}, predicted{0.0f};  // centroids of the reflected light, UI pixels
};

Highlight highlightAt(Orientation orientation, const RadianceImage& room, const char* name) {
    HeadlessScene scene = test::openHeadlessScene(kMarkup, "drop.xml", std::nullopt,
                                                  Lighting::Builder().reflectionWidth(256).orientation(orientation));
    if (!scene.ready()) return {};
    scene.lighting->submit(room.view(), Orientation{});
    const Rgba8Image image = test::drawOnce(scene);
    if (image.empty()) return {};
    writePng(image, test::outputPath(std::string("render/glass-rim-light-") + name + ".png"));
    const std::shared_ptr<const EnvironmentMaps> maps = scene.lighting->maps();
    const ShadingInputs inputs{maps.get(), orientation.lookupRotation(maps->capturedAt)};
    const glm::vec3 eye(0.5f * kSize, 0.5f * kSize, kViewerDistance);
    glm::dvec2 drawnSum(0.0), predictedSum(0.0);
    double drawnWeight = 0, predictedWeight = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const glm::vec2 pixel(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
            glm::vec2 outward;
            const float inset = -roundedRectDistance(pixel - glm::vec2(100.0f), glm::vec2(kRadius), kRadius, outward);
            if (inset < 1.0f) continue;  // the antialiased edge
            const Rgba8& p = image.at(x, y);
            const glm::vec3 linear = srgbToLinear(glm::vec3(p.r, p.g, p.b) / 255.0f);
            const double drawn = 0.2126 * linear.r + 0.7152 * linear.g + 0.0722 * linear.b;
            const glm::vec3 toEye = eye - glm::vec3(pixel, 0.0f);
            const glm::vec3 toViewer = glm::normalize(glm::vec3(toEye.x, -toEye.y, toEye.z));
            const glm::vec3 normal = lensNormal(outward, inset, kThickness);
            const glm::vec3 reflection = glm::reflect(-toViewer, normal);
            const float cosView = std::max(glm::dot(normal, toViewer), 0.0f), f = 1.0f - cosView;
            const float fresnel = 0.04f + (std::max(1.0f - kRoughness, 0.04f) - 0.04f) * f * f * f * f * f;
            const glm::vec3 reflected = glm::min(referenceSpecularLight(inputs, reflection, kRoughness) * fresnel, 1.0f);
            const double predicted = 0.2126 * reflected.r + 0.7152 * reflected.g + 0.0722 * reflected.b;
            drawnSum += drawn * glm::dvec2(pixel), drawnWeight += drawn;
            predictedSum += predicted * glm::dvec2(pixel), predictedWeight += predicted;
        }
    }
    EXPECT_GT(drawnWeight, 1.0) << name << ": no highlight drawn";
    EXPECT_GT(predictedWeight, 1.0) << name << ": the reference sees no highlight";
    return {glm::vec2(drawnSum / drawnWeight), glm::vec2(predictedSum / predictedWeight)};
}

TEST(GlassRimLight, TurningTheDeviceMovesTheHighlightAsTheReflectionVectorSays) {
    const RadianceImage room = lampRoom();
    const Highlight still = highlightAt(Orientation(), room, "still");
    const Highlight turned = highlightAt(Orientation::fromYawPitchRoll({30.0f, 0.0f, 0.0f}), room, "turned");
    const glm::vec2 drawnMove = turned.drawn - still.drawn, predictedMove = turned.predicted - still.predicted;
    std::printf("highlight still at (%.2f, %.2f) px, reference (%.2f, %.2f); turned 30 deg at (%.2f, %.2f), reference "
                "(%.2f, %.2f); moved (%+.2f, %+.2f) px, reference (%+.2f, %+.2f), difference %.3f px\n",
                still.drawn.x, still.drawn.y, still.predicted.x, still.predicted.y, turned.drawn.x, turned.drawn.y,
                turned.predicted.x, turned.predicted.y, drawnMove.x, drawnMove.y, predictedMove.x, predictedMove.y,
                glm::length(drawnMove - predictedMove));
    EXPECT_GT(glm::length(predictedMove), 5.0f) << "the turn should move the lamp's reflection across the rim";
    // Reached: 0.48, 0.15 and 0.34 px; the reference filters the chain as GL does, the centroids differ by its texels.
    EXPECT_LT(glm::length(still.drawn - still.predicted), 1.0f);
    EXPECT_LT(glm::length(turned.drawn - turned.predicted), 1.0f);
    EXPECT_LT(glm::length(drawnMove - predictedMove), 1.0f);
}

}  // namespace
}  // namespace glint
