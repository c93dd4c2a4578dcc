// Parallax occlusion mapping of bump-mapped materials: the GL render of a patch against the C++ reference
// (runtime/drawing/render/src/height_field_reference.cpp), and the direction relief moves when seen from the side.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "pixel_stats.h"
#include "render/src/height_field_reference.h"
#include "render/src/shading_reference.h"
#include "test_paths.h"
#include "markup/ui_internals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {
namespace {

constexpr int kWidth = 192, kHeight = 128;
constexpr float kViewerDistance = 160.0f;  // close, so the patch's edges are seen at up to 39 degrees off axis
constexpr float kDepth = 12.0f;             // pixels of relief
const std::string kHeightMap = "assets/textures/hammered-height.png";

// One flat ceramic patch over the whole UI, so that every pixel's normal comes from the bump map alone.
std::string patchMarkup(bool parallax) {
    return "<ui width=\"" + std::to_string(kWidth) + "\" height=\"" + std::to_string(kHeight) +
           "\" viewer-distance=\"" + std::to_string(kViewerDistance) +
           "\" dither=\"false\" bloom=\"0\" legibility-guard=\"false\">\n"
           "  <lighting tone-mapping=\"clamp\"/>\n"
           "  <materials><material name=\"relief\" extends=\"ceramic\" roughness=\"0.5\" bump-map=\"" +
           test::sourcePath(kHeightMap) + "\" bump-depth=\"" + std::to_string(kDepth) + "\" parallax=\"" +
           (parallax ? "true" : "false") + "\"/></materials>\n"
           "  <column><button material=\"relief\" width=\"" + std::to_string(kWidth) + "\" height=\"" +
           std::to_string(kHeight) + "\" bevel=\"flat\" curvature=\"0\" corner-radius=\"0\"/></column>\n</ui>\n";
}

struct Patch {
    Rgba8Image image;
    std::shared_ptr<const EnvironmentMaps> maps;
    Material material;  // as the markup resolved it
};

Patch renderPatch(bool parallax) {
    HeadlessScene scene = test::openHeadlessScene(patchMarkup(parallax), "patch.xml", std::nullopt, Lighting::Builder());
    if (!scene.ready()) return {};
    Rgba8Image image = test::drawOnce(scene);
    const Widget& patch = *UiInternals::tree(*scene.ui).root.children.at(0)->children.at(0);
    return {std::move(image), scene.lighting->maps(), patch.material};
}

glm::vec3 toViewerAt(int x, int y) {
    const glm::vec3 eye(0.5f * kWidth, 0.5f * kHeight, kViewerDistance);
    const glm::vec3 toEye = eye - glm::vec3(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, 0.0f);
    return glm::normalize(glm::vec3(toEye.x, -toEye.y, toEye.z));
}

// The parallax search is a step function of the heights: where the ray grazes a crest, GL's filter weights and the
// reference's float maths may place the crossing a little apart, and the slope read there differs.
// Reached: 0.57% of the pixels past it, 6/255 at most.
constexpr int kPixelTolerance = 3;             // of 255: the shading reference's 2, plus one for the map's slope
constexpr double kOutlierFractionBound = 0.01; // pixels allowed past it: the crests above
constexpr int kLargestBound = 8;               // of 255, for any pixel
// Without parallax there is no crest to misplace: every pixel within the shading reference's 2/255 (reached: 1).
constexpr int kBumpOnlyLargestBound = 2;

void compareWithReference(bool parallax) {
    const Patch patch = renderPatch(parallax);
    ASSERT_FALSE(patch.image.empty());
    const std::string imagePath = test::outputPath(parallax ? "render/parallax-patch.png" : "render/bump-patch.png");
    writePng(patch.image, imagePath);
    Result<Rgba8Image> heightImage = readImage8(test::sourcePath(kHeightMap));
    ASSERT_TRUE(heightImage) << heightImage.error();
    const HeightMap heights(heightImage.value());
    const ShadingInputs inputs{patch.maps.get(), glm::mat3(1.0f)};
    const Material& material = patch.material;
    int largest = 0, outliers = 0, count = 0;
    for (int y = 1; y < kHeight - 1; ++y) {
        for (int x = 1; x < kWidth - 1; ++x) {
            const glm::vec3 toViewer = toViewerAt(x, y);
            const glm::vec2 uv = glm::vec2(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) * heights.texel();
            const glm::vec2 shifted = parallax ? referenceParallaxUv(heights, uv, toViewer, kDepth) : uv;
            const glm::vec2 gradient = referenceHeightGradient(heights, shifted);
            const glm::vec3 normal = referenceTiltedNormal({0.0f, 0.0f, 1.0f}, {gradient.x, -gradient.y}, kDepth);
            const glm::vec3 linear = referenceShadeSurface(inputs, normal, toViewer, material);
            const Rgba8& actual = patch.image.at(x, y);
            const int channels[3] = {actual.r, actual.g, actual.b};
            int worst = 0;
            for (int c = 0; c < 3; ++c) {
                const int expected = static_cast<int>(std::floor(linearToSrgb(std::clamp(linear[c], 0.0f, 1.0f)) * 255.0f + 0.5f));
                worst = std::max(worst, std::abs(expected - channels[c]));
            }
            largest = std::max(largest, worst);
            outliers += worst > kPixelTolerance ? 1 : 0;
            ++count;
        }
    }
    const double fraction = static_cast<double>(outliers) / count;
    const double fractionBound = parallax ? kOutlierFractionBound : 0.0;
    const int largestBound = parallax ? kLargestBound : kBumpOnlyLargestBound;
    std::printf("%s patch: %.3f%% of pixels past %d/255 (bound %.1f%%), largest difference %d/255 (bound %d)\n",
                parallax ? "parallax" : "bump-only", 100.0 * fraction, kPixelTolerance, 100.0 * fractionBound, largest,
                largestBound);
    EXPECT_LE(fraction, fractionBound) << "see " << imagePath;
    EXPECT_LE(largest, largestBound) << "see " << imagePath;
}

TEST(Parallax, GlMatchesTheReferenceOnAnObliquelySeenPatch) { compareWithReference(true); }

TEST(Parallax, BumpMapWithoutParallaxMatchesTheReference) { compareWithReference(false); }

// The shift (whole pixels, UI axes) that best maps the flat-read relief onto the parallax one inside a window.
glm::ivec2 bestShift(const Rgba8Image& flat, const Rgba8Image& deep, int x0, int y0, int x1, int y1) {
    glm::ivec2 best(0);
    double bestError = std::numeric_limits<double>::max();
    for (int dy = -8; dy <= 8; ++dy) {
        for (int dx = -8; dx <= 8; ++dx) {
            double error = 0;
            for (int y = y0; y < y1; ++y) {
                for (int x = x0; x < x1; ++x) {
                    const double d = test::luma(deep.at(x, y)) - test::luma(flat.at(x - dx, y - dy));
                    error += d * d;
                }
            }
            if (error < bestError) bestError = error, best = {dx, dy};
        }
    }
    return best;
}

// Relief lies below the surface, so from the side its deep parts are seen nearer the point beneath the eye (the
// UI's centre), by up to the depth times the sideways-per-depth of the view ray (offset-limited to 1).
TEST(Parallax, ReliefSeenFromTheSideShiftsTowardThePointBeneathTheEye) {
    const Patch flat = renderPatch(false), deep = renderPatch(true);
    ASSERT_FALSE(flat.image.empty() || deep.image.empty());
    writePng(flat.image, test::outputPath("render/parallax-off.png"));
    constexpr int kWindow = 28, kMargin = 12;
    constexpr float kHalfWindow = 0.5f * static_cast<float>(kWindow);
    struct Window {
        const char* where;
        int x0, y0;
    };
    const Window windows[] = {{"upper left", kMargin, kMargin},
                              {"upper right", kWidth - kMargin - kWindow, kMargin},
                              {"lower left", kMargin, kHeight - kMargin - kWindow},
                              {"lower right", kWidth - kMargin - kWindow, kHeight - kMargin - kWindow}};
    for (const Window& w : windows) {
        const glm::ivec2 shift = bestShift(flat.image, deep.image, w.x0, w.y0, w.x0 + kWindow, w.y0 + kWindow);
        // Toward the centre, in UI pixels; the most a ray can move is the full depth at the window's centre.
        const glm::vec2 centre(static_cast<float>(w.x0) + kHalfWindow, static_cast<float>(w.y0) + kHalfWindow);
        const glm::vec3 toViewer = toViewerAt(static_cast<int>(centre.x), static_cast<int>(centre.y));
        const glm::vec2 fullShift = kDepth * glm::vec2(toViewer.x, -toViewer.y) / toViewer.z;
        std::printf("%-11s: relief moved (%d, %d) px; the full depth would move it (%.1f, %.1f)\n", w.where, shift.x,
                    shift.y, fullShift.x, fullShift.y);
        for (int axis = 0; axis < 2; ++axis) {
            EXPECT_GT(static_cast<float>(shift[axis]) * fullShift[axis], 0.0f) << w.where << ": axis " << axis << " moved the wrong way";
            EXPECT_LE(std::abs(static_cast<float>(shift[axis])), std::abs(fullShift[axis]) + 0.5f)
                << w.where << ": moved further than the relief is deep";
        }
    }
}

}  // namespace
}  // namespace glint
