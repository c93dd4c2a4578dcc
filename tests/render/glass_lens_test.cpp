// Liquid glass's lens: the C++ reference (runtime/drawing/render/src/glass_lens.h) against an independent
// trace of the rim's optics, and the shader against the reference, by where vertical stripes behind a lensing
// panel are seen: unmoved behind its flat middle, moved inward (the rim magnifies) behind its rims.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "render/src/glass_lens.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {
namespace {

constexpr float kThickness = 24.0f;
constexpr float kIor = 1.5f;

// Seen head on, the rim's face at `inset` is tilted by alpha with sin(alpha) = 1 - inset / thickness (a quarter
// circle); the ray refracts to beta = asin(sin(alpha) / ior) from the normal, so it leans alpha - beta inward and
// crosses the glass's height h = thickness * cos(alpha) down to the screen.
float tracedInwardShift(float inset) {
    const float alpha = std::asin(1.0f - inset / kThickness);
    const float beta = std::asin(std::sin(alpha) / kIor);
    return kThickness * std::cos(alpha) * std::tan(alpha - beta);
}

TEST(GlassLens, HeightIsFlatInTheMiddleAndRoundsOverTheRim) {
    EXPECT_EQ(lensHeight(0.0f, kThickness), 0.0f);
    EXPECT_EQ(lensHeight(kThickness, kThickness), kThickness);
    EXPECT_EQ(lensHeight(3.0f * kThickness, kThickness), kThickness);
    float previous = 0.0f;
    for (float inset = 0.5f; inset <= kThickness; inset += 0.5f) {
        const float height = lensHeight(inset, kThickness);
        EXPECT_GT(height, previous) << "at inset " << inset;
        previous = height;
        // The normal is the height field's: its tilt is the slope of the rim's circle.
        const glm::vec3 normal = lensNormal({1.0f, 0.0f}, inset, kThickness);
        const float slope = (lensHeight(inset + 0.01f, kThickness) - lensHeight(inset - 0.01f, kThickness)) / 0.02f;
        if (inset < kThickness - 0.5f) {
            EXPECT_NEAR(normal.x / normal.z, slope, 2e-2f * std::max(1.0f, slope)) << "at inset " << inset;
        }
    }
}

TEST(GlassLens, OffsetMatchesATraceOfTheRimSeenHeadOn) {
    float largest = 0.0f;
    for (float inset = 0.25f; inset < 2.0f * kThickness; inset += 0.25f) {
        const glm::vec2 offset = lensOffset({0.0f, 0.0f, 1.0f}, {1.0f, 0.0f}, inset, kThickness, kIor);
        const float expected = inset >= kThickness ? 0.0f : -tracedInwardShift(inset);  // inward is -x here
        largest = std::max(largest, std::abs(offset.x - expected));
        EXPECT_EQ(offset.y, 0.0f);
    }
    std::printf("lens offset against the angle trace: largest difference %.2g px\n", largest);
    EXPECT_LT(largest, 1e-3f);
}

TEST(GlassLens, FlatMiddleShiftsNothingFromAnyView) {
    for (const glm::vec3 toViewer : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.4f, -0.3f, 1.0f))}) {
        const glm::vec2 offset = lensOffset(toViewer, {0.0f, -1.0f}, kThickness + 1.0f, kThickness, kIor);
        EXPECT_EQ(offset, glm::vec2(0.0f));
    }
}

// A stripe row behind a lensing panel, drawn with or without the stripes and the panel.
constexpr int kWidth = 320, kHeight = 160;
constexpr float kViewerDistance = 600.0f;
constexpr int kRow = 80;                       // the panel's middle row, where its nearest edges are its sides
struct Stripe {
    const char* where;
    float left;  // UI pixels; every stripe is 4 wide
};
const Stripe kStripes[] = {{"left rim", 54.0f}, {"flat middle", 158.0f}, {"right rim", 266.0f}};
constexpr float kStripeWidth = 4.0f;

std::string stripeMarkup(bool stripes, bool glass) {
    std::string row;
    float x = 0.0f;
    for (const Stripe& s : kStripes) {
        row += "<spacer width=\"" + std::to_string(s.left - x) + "\"/>";
        row += stripes ? "<button material=\"plastic\" tint=\"#fff\" bevel=\"flat\" curvature=\"0\" corner-radius=\"0\" "
                         "width=\"4\" height=\"fill\"/>"
                       : "<spacer width=\"4\"/>";
        x = s.left + kStripeWidth;
    }
    return "<ui width=\"" + std::to_string(kWidth) + "\" height=\"" + std::to_string(kHeight) +
           "\" viewer-distance=\"" + std::to_string(kViewerDistance) +
           "\" dither=\"false\" bloom=\"0\" legibility-guard=\"false\" background=\"#000\">\n"
           "  <lighting tone-mapping=\"clamp\"/>\n"
           "  <materials><material name=\"lens\" extends=\"liquid-glass\" frost=\"0\" dispersion=\"0\" thickness=\"" +
           std::to_string(kThickness) + "\" ior=\"" + std::to_string(kIor) + "\"/></materials>\n"
           "  <stack width=\"fill\" height=\"fill\" align=\"center\">\n"
           "    <row width=\"fill\" height=\"fill\">" + row + "</row>\n" +
           (glass ? "    <glass-panel material=\"lens\" width=\"240\" height=\"120\" corner-radius=\"30\"/>\n" : "") +
           "  </stack>\n</ui>\n";
}

Rgba8Image render(bool stripes, bool glass) {
    HeadlessScene scene = test::openHeadlessScene(stripeMarkup(stripes, glass), "stripes.xml");
    return test::drawOnce(scene);
}

double linearLuma(const Rgba8& p) {
    const glm::vec3 c = srgbToLinear(glm::vec3(p.r, p.g, p.b) / 255.0f);
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

glm::vec3 toViewerAt(float x, float y) {
    const glm::vec3 toEye = glm::vec3(0.5f * kWidth, 0.5f * kHeight, kViewerDistance) - glm::vec3(x, y, 0.0f);
    return glm::normalize(glm::vec3(toEye.x, -toEye.y, toEye.z));
}

// The fraction of a stripe's radiance a bilinear read at window x `at` takes: its pixels are 1, the rest 0.
float stripeRead(float at, float left) {
    const auto covered = [left](int column) {
        const float x = static_cast<float>(column);
        return x >= left && x < left + kStripeWidth ? 1.0f : 0.0f;
    };
    const float texel = at - 0.5f;
    const int below = static_cast<int>(std::floor(texel));
    const float t = texel - static_cast<float>(below);
    return covered(below) * (1.0f - t) + covered(below + 1) * t;
}

// The light of a clear pane that passes through the face (Schlick with roughness, shading.glsl).
float transmittedFraction(glm::vec3 normal, glm::vec3 toViewer, float roughness) {
    const float f0 = 0.04f, grazing = std::max(1.0f - roughness, f0);
    const float x = 1.0f - std::max(glm::dot(normal, toViewer), 0.0f);
    return 1.0f - (f0 + (grazing - f0) * x * x * x * x * x);
}

TEST(GlassLens, ShaderMovesStripesAsTheReferenceDoes) {
    const Rgba8Image withBoth = render(true, true), glassOnly = render(false, true), stripesOnly = render(true, false);
    ASSERT_FALSE(withBoth.empty() || glassOnly.empty() || stripesOnly.empty());
    writePng(withBoth, test::outputPath("render/glass-lens-stripes.png"));
    constexpr float kRoughness = 0.05f;  // liquid-glass's
    const float y = static_cast<float>(kRow) + 0.5f;
    const glm::vec2 halfSize(120.0f, 60.0f), centre(160.0f, 80.0f);
    for (const Stripe& stripe : kStripes) {
        // Where the stripe is seen: the centroid, over a window around it, of the light it adds through the glass.
        double measuredSum = 0, measuredWeight = 0, predictedSum = 0, predictedWeight = 0, bare = 0, bareWeight = 0;
        for (int x = static_cast<int>(stripe.left) - 16; x < static_cast<int>(stripe.left) + 20; ++x) {
            const float px = static_cast<float>(x) + 0.5f;
            const double added = std::max(0.0, linearLuma(withBoth.at(x, kRow)) - linearLuma(glassOnly.at(x, kRow)));
            measuredSum += added * px, measuredWeight += added;
            const double own = linearLuma(stripesOnly.at(x, kRow));
            bare += own * px, bareWeight += own;
            glm::vec2 outward;
            const float inset = -roundedRectDistance(glm::vec2(px, y) - centre, halfSize, 30.0f, outward);
            if (inset <= 0.0f) continue;
            const glm::vec3 toViewer = toViewerAt(px, y);
            const glm::vec2 offset = lensOffset(toViewer, outward, inset, kThickness, kIor);
            const double weight = stripeRead(px + offset.x, stripe.left) *
                                  transmittedFraction(lensNormal(outward, inset, kThickness), toViewer, kRoughness);
            predictedSum += weight * px, predictedWeight += weight;
        }
        ASSERT_GT(measuredWeight, 0.0) << stripe.where;
        ASSERT_GT(predictedWeight, 0.0) << stripe.where;
        const double measured = measuredSum / measuredWeight, predicted = predictedSum / predictedWeight;
        const double own = bare / bareWeight;
        std::printf("%-11s: stripe at %.2f px is seen at %.2f px through the glass, the reference says %.2f px "
                    "(shift %+.2f against %+.2f, difference %.3f px)\n",
                    stripe.where, own, measured, predicted, measured - own, predicted - own, measured - predicted);
        EXPECT_NEAR(measured, predicted, 0.02) << stripe.where;  // reached: 0.007 px
    }
}

}  // namespace
}  // namespace glint
