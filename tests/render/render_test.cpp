// Renders through the real headless EGL backend (llvmpipe without a GPU) and checks what a person would see.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "pixel_stats.h"
#include "test_paths.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

struct Frame {
    Rgba8Image image;
    std::string error;
};

Frame render(const std::string& uiPath, Orientation orientation = {},
             const RadianceImage* environment = nullptr) {
    UiLoadResult loaded = Ui::loadFile(test::sourcePath(uiPath));
    if (!loaded.ui) return {{}, "UI failed to load"};
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().orientation(orientation).build();
    if (!lighting) return {{}, lighting.error()};
    if (environment) lighting.value()->submit(environment->view(), Orientation{});
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(loaded.ui->declaredSize());
    if (!backend) return {{}, backend.error()};
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    if (!renderer) return {{}, renderer.error()};
    if (Result<bool> drawn = renderer.value()->render(*loaded.ui, *lighting.value()); !drawn) return {{}, drawn.error()};
    return {renderer.value()->readPixels(), {}};
}

constexpr const char* kFirstButton = "samples/first-button/first-button.xml";
// The face of the first-button sample's button, inside its bevel (the button spans 60..260 x 58..122).
constexpr int kFaceX0 = 80, kFaceY0 = 74, kFaceX1 = 240, kFaceY1 = 106;

TEST(Render, ChromeButtonReflectsTheStudioWithHighlightsAndAGradient) {
    const Frame frame = render(kFirstButton);
    ASSERT_TRUE(frame.error.empty()) << frame.error;
    writePng(frame.image, test::outputPath("render/first-button.png"));
    const test::RegionStats face = test::regionStats(frame.image, kFaceX0, kFaceY0, kFaceX1, kFaceY1);
    const test::RegionStats button = test::regionStats(frame.image, 60, 58, 260, 122);
    std::printf("face luma mean %.1f stddev %.1f range %.0f..%.0f; button max %.0f\n", face.meanLuma,
                face.lumaStdDev, face.minLuma, face.maxLuma, button.maxLuma);
    EXPECT_GT(face.meanLuma, 40.0) << "the face is nearly black";
    EXPECT_GT(face.lumaStdDev, 8.0) << "the face is a flat fill, not a reflection";
    EXPECT_GT(button.maxLuma, 220.0) << "no specular highlight from the light boxes";
    // The background keeps its authored colour (#1b1e23) up to the +-1 LSB dither.
    const test::RegionStats corner = test::regionStats(frame.image, 0, 0, 20, 20);
    EXPECT_NEAR(corner.meanRed, 0x1b, 1.0);
    EXPECT_NEAR(corner.meanGreen, 0x1e, 1.0);
    EXPECT_NEAR(corner.meanBlue, 0x23, 1.0);
}

TEST(Render, TurningTheDeviceChangesTheReflection) {
    const Frame still = render(kFirstButton);
    const Frame turned = render(kFirstButton, Orientation::fromYawPitchRoll({40.0f, 20.0f, 0.0f}));
    ASSERT_TRUE(still.error.empty() && turned.error.empty()) << still.error << turned.error;
    writePng(turned.image, test::outputPath("render/first-button-turned.png"));
    double difference = 0;
    for (int y = kFaceY0; y < kFaceY1; ++y) {
        for (int x = kFaceX0; x < kFaceX1; ++x) difference += std::abs(test::luma(still.image.at(x, y)) - test::luma(turned.image.at(x, y)));
    }
    difference /= (kFaceX1 - kFaceX0) * (kFaceY1 - kFaceY0);
    std::printf("mean face luma change after turning 40/20 degrees: %.1f of 255\n", difference);
    EXPECT_GT(difference, 10.0);
}

TEST(Render, SameInputGivesTheSamePixels) {
    const Frame first = render("samples/showcase/showcase.xml");
    const Frame second = render("samples/showcase/showcase.xml");
    ASSERT_TRUE(first.error.empty() && second.error.empty()) << first.error << second.error;
    EXPECT_EQ(test::maxChannelDifference(first.image, second.image), 0);
}

TEST(Render, ARedEnvironmentMakesChromeRed) {
    const RadianceImage red(64, 32, glm::vec3(0.8f, 0.05f, 0.05f));
    const Frame frame = render(kFirstButton, {}, &red);
    ASSERT_TRUE(frame.error.empty()) << frame.error;
    const test::RegionStats face = test::regionStats(frame.image, kFaceX0, kFaceY0, kFaceX1, kFaceY1);
    std::printf("face under a red environment: r %.1f g %.1f b %.1f\n", face.meanRed, face.meanGreen, face.meanBlue);
    EXPECT_GT(face.meanRed, 3.0 * face.meanGreen);
    EXPECT_GT(face.meanRed, 100.0);
}

// An environment whose front hemisphere (z > 0, toward the user) is grey and whose back is `back`.
RadianceImage frontBackEnvironment(glm::vec3 back) {
    RadianceImage image(128, 64);
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            // Equirect: the centre column is -z, so |u - 0.5| < 0.25 is the back hemisphere.
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(image.width());
            image.at(x, y) = std::abs(u - 0.5f) < 0.25f ? back : glm::vec3(0.5f);
        }
    }
    return image;
}

Rgba8Image renderWith(const std::string& markup, const RadianceImage& environment) {
    HeadlessScene scene = test::openHeadlessScene(markup, "case.xml", std::nullopt, Lighting::Builder());
    if (scene.ready()) scene.lighting->submit(environment.view(), Orientation{});
    return test::drawOnce(scene);
}

TEST(Render, BackHemisphereChangesGlassButNotAMirrorFacingTheUser) {
    const std::string markup = R"(<ui width="200" height="100" legibility-guard="false" bloom="0">
  <row><button material="chrome" width="100" height="100" bevel="flat" curvature="0" corner-radius="0"/>
       <glass-panel width="100" height="100" bevel="flat" corner-radius="0"/></row></ui>)";
    const Rgba8Image blueBack = renderWith(markup, frontBackEnvironment({0.05f, 0.1f, 0.9f}));
    const Rgba8Image redBack = renderWith(markup, frontBackEnvironment({0.9f, 0.1f, 0.05f}));
    const test::RegionStats mirrorBlue = test::regionStats(blueBack, 20, 20, 80, 80);
    const test::RegionStats mirrorRed = test::regionStats(redBack, 20, 20, 80, 80);
    const test::RegionStats glassBlue = test::regionStats(blueBack, 120, 20, 180, 80);
    const test::RegionStats glassRed = test::regionStats(redBack, 120, 20, 180, 80);
    std::printf("mirror: blue back r %.1f b %.1f, red back r %.1f b %.1f\n", mirrorBlue.meanRed, mirrorBlue.meanBlue,
                mirrorRed.meanRed, mirrorRed.meanBlue);
    std::printf("glass:  blue back r %.1f b %.1f, red back r %.1f b %.1f\n", glassBlue.meanRed, glassBlue.meanBlue,
                glassRed.meanRed, glassRed.meanBlue);
    EXPECT_NEAR(mirrorBlue.meanRed, mirrorRed.meanRed, 1.0);
    EXPECT_NEAR(mirrorBlue.meanBlue, mirrorRed.meanBlue, 1.0);
    EXPECT_GT(glassBlue.meanBlue, glassBlue.meanRed + 60.0);
    EXPECT_GT(glassRed.meanRed, glassRed.meanBlue + 60.0);
}

}  // namespace
}  // namespace glint
