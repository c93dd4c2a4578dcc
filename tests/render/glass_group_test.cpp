// A glass group's merged shape: the C++ field (runtime/drawing/render/src/glass_group_field.h) against what the
// smooth minimum promises (a bridge exactly when the gap is under the spacing, nothing changed farther apart than
// twice it, a gradient that is the field's), and the shader against the C++ field, pixel by pixel, through the
// coverage it draws.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "markup/ui_internals.h"
#include "render/src/glass_group_field.h"
#include "render/src/glass_lens.h"
#include "test_paths.h"
#include "widgets/frame_description.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {
namespace {

LitSurface disc(float x, float y, float diameter) {
    LitSurface s;
    s.rect = {x, y, diameter, diameter};
    s.shape.cornerRadius = 0.5f * diameter;
    return s;
}

// Two discs of diameter 80 side by side, `gap` apart, in a group of `spacing`.
GlassGroupDraw pair(float gap, float spacing) { return {{disc(0, 0, 80), disc(80 + gap, 0, 80)}, spacing}; }

TEST(GlassGroup, TwoShapesAreBridgedExactlyWhenTheirGapIsUnderTheSpacing) {
    constexpr float kSpacing = 20.0f;
    for (const float gap : {4.0f, 12.0f, 19.5f, 20.5f, 30.0f}) {
        const glm::vec2 middle(80.0f + 0.5f * gap, 40.0f);
        const float distance = groupField(pair(gap, kSpacing), middle).distance;
        // At the middle both discs are gap / 2 away, and the blend takes k / 4 = spacing / 2 off.
        EXPECT_NEAR(distance, 0.5f * gap - 0.5f * kSpacing, 1e-4f) << "gap " << gap;
        EXPECT_EQ(distance < 0.0f, gap < kSpacing) << "gap " << gap;
    }
}

TEST(GlassGroup, ShapesFartherApartThanTwiceTheSpacingKeepTheirOwnOutlines) {
    const GlassGroupDraw group = pair(50.0f, 20.0f);
    for (float x = -10.0f; x < 180.0f; x += 0.5f) {
        for (const float y : {-10.0f, 0.0f, 40.0f, 85.0f}) {
            glm::vec2 unused;
            const float a = roundedRectDistance(glm::vec2(x, y) - glm::vec2(40, 40), glm::vec2(40), 40, unused);
            const float b = roundedRectDistance(glm::vec2(x, y) - glm::vec2(170, 40), glm::vec2(40), 40, unused);
            const float nearest = std::min(a, b), merged = groupField(group, {x, y}).distance;
            // Within |a - b| < k of each other the discs blend; beyond, the nearer is the field.
            if (std::abs(a - b) >= glassMergeRadius(group.spacing)) EXPECT_EQ(merged, nearest) << x << ", " << y;
            else EXPECT_LE(merged, nearest) << x << ", " << y;
        }
    }
}

TEST(GlassGroup, TheBlendedGradientIsTheFieldsOwn) {
    const GlassGroupDraw group{{disc(0, 0, 80), disc(92, 10, 60), disc(40, 70, 50)}, 24.0f};
    float worst = 0.0f;
    for (float y = -20.5f; y < 140.0f; y += 3.0f) {
        for (float x = -20.5f; x < 180.0f; x += 3.0f) {
            constexpr float h = 1e-2f;
            const glm::vec2 numeric =
                glm::vec2(groupField(group, {x + h, y}).distance - groupField(group, {x - h, y}).distance,
                          groupField(group, {x, y + h}).distance - groupField(group, {x, y - h}).distance) /
                (2.0f * h);
            worst = std::max(worst, glm::length(numeric - groupField(group, {x, y}).gradient));
        }
    }
    std::printf("merged field's gradient against its central differences: largest difference %.2g\n", worst);
    EXPECT_LT(worst, 0.004f);  // reached: 0.0013, the central differences' own error
}

TEST(GlassGroup, TheMemberTextureGrowsByRowsWithTheMembers) {
    GlassGroupDraw group{{}, 8.0f};
    for (int i = 0; i < 1000; ++i) group.members.push_back(disc(static_cast<float>(i), 2.0f, 10.0f));
    const GroupMemberTexels texels = groupMemberTexels(group);
    EXPECT_EQ(texels.width, kGroupTexelsPerRow);
    EXPECT_EQ(texels.height, (3000 + kGroupTexelsPerRow - 1) / kGroupTexelsPerRow);
    // The 999th member's rectangle starts at its texel, past the first row.
    const std::size_t texel = 3 * 999;
    EXPECT_EQ(texels.rgba[4 * texel], 999.0f);
    EXPECT_EQ(texels.rgba[4 * texel + 2], 10.0f);
}

// A group of three glowing plates, drawn as opaque plates (reduce-transparency) so that each pixel is the group's
// coverage times one colour; `solid` draws one plate over the whole frame instead, the colour alone.
constexpr int kWidth = 320, kHeight = 160;
std::string groupMarkup(bool solid) {
    const std::string look = "bevel=\"flat\" curvature=\"0\" padding=\"0\" emission=\"#ffffff\" emission-strength=\"0.5\"";
    const std::string body =
        solid ? "<glass-panel width=\"fill\" height=\"fill\" corner-radius=\"0\" " + look + "/>"
              : "<glass-group spacing=\"22\"><row spacing=\"14\" align=\"center\">"
                "<glass-panel width=\"90\" height=\"90\" corner-radius=\"45\" " + look + "/>"
                "<glass-panel width=\"90\" height=\"90\" corner-radius=\"45\" " + look + "/>"
                "<glass-panel width=\"60\" height=\"40\" corner-radius=\"12\" " + look + "/>"
                "</row></glass-group>";
    return "<ui width=\"" + std::to_string(kWidth) + "\" height=\"" + std::to_string(kHeight) +
           "\" bloom=\"0\" dither=\"false\" legibility-guard=\"false\" background=\"#000\" reduce-transparency=\"true\">\n"
           "  <lighting tone-mapping=\"clamp\"/>\n"
           "  <stack width=\"fill\" height=\"fill\" align=\"center\">" + body + "</stack>\n</ui>\n";
}

float linear(const Rgba8& p) { return srgbToLinear(static_cast<float>(p.g) / 255.0f); }

TEST(GlassGroup, ShaderDrawsTheMergedShapeTheReferenceComputes) {
    HeadlessScene scene = test::openHeadlessScene(groupMarkup(false), "group.xml");
    HeadlessScene solidScene = test::openHeadlessScene(groupMarkup(true), "solid.xml");
    ASSERT_TRUE(scene.ready() && solidScene.ready());
    const Rgba8Image drawn = test::drawOnce(scene), solid = test::drawOnce(solidScene);
    ASSERT_FALSE(drawn.empty() || solid.empty());
    writePng(drawn, test::outputPath("render/glass-group-coverage.png"));
    // What the shader is given: the frame description's group.
    FrameDescription frame;
    UiInternals::prepareFrame(*scene.ui, {kWidth, kHeight}, 1.0f, frame);
    const GlassGroupDraw* group = nullptr;
    for (const DrawCommand& command : frame.commands) {
        if (const auto* found = std::get_if<GlassGroupDraw>(&command)) group = found;
    }
    ASSERT_NE(group, nullptr);
    ASSERT_EQ(group->members.size(), 3u);
    float worst = 0.0f, drawnArea = 0.0f, referenceArea = 0.0f;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const float colour = linear(solid.at(x, y));
            ASSERT_GT(colour, 0.3f) << "the plate's colour at " << x << ", " << y;
            const float coverage = linear(drawn.at(x, y)) / colour;
            const GroupFieldPoint p = groupField(*group, {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
            const float expected = std::clamp(0.5f - p.distance, 0.0f, 1.0f) * p.opacity;
            worst = std::max(worst, std::abs(coverage - expected));
            drawnArea += coverage, referenceArea += expected;
        }
    }
    std::printf("merged group: coverage drawn against the reference's, largest difference %.4f; area %.1f px "
                "against %.1f px\n",
                worst, drawnArea, referenceArea);
    EXPECT_LT(worst, 0.02f);  // reached: 0.0089, the 8-bit sRGB step over the plate's colour
    EXPECT_NEAR(drawnArea, referenceArea, 1.0f);
    // The three members are one shape: the column midway between the discs is covered across a neck.
    const int neck = static_cast<int>(group->members[0].rect.x + group->members[0].rect.width + 7.0f);
    EXPECT_GT(linear(drawn.at(neck, kHeight / 2)) / linear(solid.at(neck, kHeight / 2)), 0.99f);
}

}  // namespace
}  // namespace glint
