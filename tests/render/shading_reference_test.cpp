// Pins the shader to its C++ reference: flat patches of each material are rendered through GL (no tone curve, no
// dither, no bloom) and every pixel is compared with runtime/drawing/render/src/shading_reference.cpp.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "render/src/shading_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

constexpr int kPatch = 48;
constexpr const char* kMaterials[] = {"chrome", "gold", "plastic", "ceramic", "brushed-metal"};
constexpr int kTolerance = 2;  // of 255: half-float maps and GPU filter weights against float maths

std::string patchesMarkup() {
    std::string markup = "<ui width=\"" + std::to_string(kPatch * 5) + "\" height=\"" + std::to_string(kPatch) +
                         "\" dither=\"false\" bloom=\"0\" legibility-guard=\"false\">\n"
                         "  <lighting tone-mapping=\"clamp\"/>\n  <row>\n";
    for (const char* material : kMaterials) {
        markup += "    <button material=\"" + std::string(material) + "\" width=\"" + std::to_string(kPatch) +
                  "\" height=\"" + std::to_string(kPatch) + "\" bevel=\"flat\" curvature=\"0\" corner-radius=\"0\"/>\n";
    }
    return markup + "  </row>\n</ui>\n";
}

void comparePatches(YawPitchRollDegrees angles) {
    UiLoadResult loaded = Ui::loadString(patchesMarkup(), "patches.xml");
    ASSERT_TRUE(loaded.ui) << (loaded.diagnostics.empty() ? "" : formatDiagnostic(loaded.diagnostics[0]));
    const Orientation orientation = Orientation::fromYawPitchRoll(angles);
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().orientation(orientation).build();
    ASSERT_TRUE(lighting) << lighting.error();
    const PixelSize size = loaded.ui->declaredSize();
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(size);
    ASSERT_TRUE(backend) << backend.error();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    ASSERT_TRUE(renderer) << renderer.error();
    ASSERT_TRUE(renderer.value()->render(*loaded.ui, *lighting.value()));
    const Rgba8Image image = renderer.value()->readPixels();

    const std::shared_ptr<const EnvironmentMaps> maps = lighting.value()->maps();
    const ShadingInputs inputs{maps.get(), orientation.lookupRotation(maps->capturedAt)};
    const float width = static_cast<float>(size.width), height = static_cast<float>(size.height);
    const glm::vec3 eye(0.5f * width, 0.5f * height, 2.5f * std::max(width, height));
    for (int patch = 0; patch < 5; ++patch) {
        const Material material = *builtinMaterial(kMaterials[patch]);
        int largest = 0;
        double sum = 0;
        int count = 0;
        for (int y = 1; y < kPatch - 1; ++y) {
            for (int x = patch * kPatch + 1; x < (patch + 1) * kPatch - 1; ++x) {
                const glm::vec3 toEye = eye - glm::vec3(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, 0.0f);
                const glm::vec3 toViewer = glm::normalize(glm::vec3(toEye.x, -toEye.y, toEye.z));
                Material grooved = material;  // brushed metal's grooves (widget.frag.glsl) scale its reflection
                if (material.anisotropy > 0.0f) {
                    const glm::vec2 local(static_cast<float>(x - patch * kPatch) + 0.5f - 0.5f * kPatch,
                                          static_cast<float>(y) + 0.5f - 0.5f * kPatch);
                    grooved.attReflection *=
                        1.0f + 0.35f * material.anisotropy * referenceBrushGrooves(local, material.brushAngleDegrees);
                    // A pixel whose centre falls on a groove's edge (0.8 a pixel: every fifth row here) takes the
                    // groove on either side as the interpolated position rounds; neither side is wrong there.
                    const float across = 0.8f * local.y;
                    if (std::abs(across - std::round(across)) < 1e-3f) continue;
                }
                const glm::vec3 linear = referenceShadeSurface(inputs, {0.0f, 0.0f, 1.0f}, toViewer, grooved);
                const Rgba8& actual = image.at(x, y);
                const int channels[3] = {actual.r, actual.g, actual.b};
                for (int c = 0; c < 3; ++c) {
                    const float encoded = linearToSrgb(std::clamp(linear[c], 0.0f, 1.0f));
                    const int expected = static_cast<int>(std::floor(encoded * 255.0f + 0.5f));
                    const int difference = std::abs(expected - channels[c]);
                    largest = std::max(largest, difference);
                    sum += difference;
                    ++count;
                }
            }
        }
        std::printf("%-13s orientation %g,%g,%g: largest difference %d/255 (bound %d), mean %.3f\n", kMaterials[patch],
                    angles.yaw, angles.pitch, angles.roll, largest, kTolerance, sum / count);
        EXPECT_LE(largest, kTolerance) << kMaterials[patch];
    }
}

TEST(ShadingReference, GlMatchesTheReferenceForEveryMaterial) { comparePatches({0.0f, 0.0f, 0.0f}); }

TEST(ShadingReference, GlMatchesTheReferenceWithTheDeviceTurned) { comparePatches({35.0f, -20.0f, 10.0f}); }

}  // namespace
}  // namespace glint
