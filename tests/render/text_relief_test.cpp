// Engraved and embossed text: the letters are the plate's own surface with its normal tilted over their blurred
// coverage, so under light from above an engraved letter's lower wall (facing up) is bright and its upper wall
// (facing down) dark, and an embossed letter the other way round; an engraved letter's cut lies inside its glyph.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "markup/ui_internals.h"
#include "pixel_stats.h"
#include "test_paths.h"
#include "text/font_library.h"
#include "text/paragraph.h"
#include "widgets/frame_description.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace glint {
namespace {

// Bright sky above the horizon, dark ground below (equirect: row 0 is +y).
RadianceImage lightFromAbove() {
    RadianceImage image(64, 32);
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) image.at(x, y) = glm::vec3(y < image.height() / 2 ? 1.0f : 0.03f);
    }
    return image;
}

// A flat plastic plate with a label on it: `relief` as the label's; "bare" for the plate alone (the text has no
// alpha), or "white" for flat white letters on no plate, which shows where the glyphs' coverage is.
std::string plateMarkup(const std::string& relief, const std::string& depth = "3", float opacity = 1.0f) {
    const bool coverage = relief == "white";
    const std::string letters = coverage          ? R"(color="#ffffff")"
                                : relief == "bare" ? R"(color="#00000000")"
                                                   : R"(relief=")" + relief + R"(" relief-depth=")" + depth + R"(")";
    return std::string(R"(<ui width="240" height="100" dither="false" bloom="0" legibility-guard="false" background="#000000">
  <lighting tone-mapping="clamp"/>
  <column opacity=")") + std::to_string(opacity) + R"(" )" + (coverage ? "" : R"(material="plastic" )") +
           R"(width="240" height="100" padding="10" bevel="flat" curvature="0" corner-radius="0">
    <label text="HEH" font-size="64" )" +
           letters + R"(/>
  </column>
</ui>)";
}

Rgba8Image render(const std::string& relief, const std::string& depth = "3", float opacity = 1.0f) {
    HeadlessScene scene =
        test::openHeadlessScene(plateMarkup(relief, depth, opacity), "plate.xml", std::nullopt, Lighting::Builder());
    if (!scene.ready()) return {};
    const RadianceImage sky = lightFromAbove();
    scene.lighting->submit(sky.view(), Orientation{});
    Rgba8Image image = test::drawOnce(scene);
    writePng(image, test::outputPath("render/text-relief-" + relief + (opacity < 1.0f ? "-translucent" : "") + ".png"));
    return image;
}

struct EdgeLuma {
    double upper = 0, lower = 0;  // mean luma on the letters' upper and lower edges
};

// Upper edges are where the coverage grows downward (UI y down), lower edges where it falls; a few pixels either side
// of the coverage edge hold the tilted walls.
EdgeLuma edgeLuma(const Rgba8Image& coverage, const Rgba8Image& image) {
    double upperSum = 0, lowerSum = 0;
    int upperCount = 0, lowerCount = 0;
    for (int y = 2; y < coverage.height() - 2; ++y) {
        for (int x = 0; x < coverage.width(); ++x) {
            const double rise = test::luma(coverage.at(x, y + 2)) - test::luma(coverage.at(x, y - 2));
            if (rise > 128.0) upperSum += test::luma(image.at(x, y)), ++upperCount;
            if (rise < -128.0) lowerSum += test::luma(image.at(x, y)), ++lowerCount;
        }
    }
    EXPECT_GT(upperCount, 50);
    EXPECT_GT(lowerCount, 50);
    return {upperSum / std::max(upperCount, 1), lowerSum / std::max(lowerCount, 1)};
}

struct Difference {
    int largest = 0;   // of 255, over the channels
    int compared = 0;  // pixels
};

// The largest channel difference between `a` and `b` over the pixels `where(x, y)` selects.
template <typename Where>
Difference largestDifference(const Rgba8Image& a, const Rgba8Image& b, Where where) {
    Difference d;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            if (!where(x, y)) continue;
            const Rgba8 &p = a.at(x, y), &q = b.at(x, y);
            d.largest = std::max({d.largest, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            ++d.compared;
        }
    }
    return d;
}

constexpr double kWallContrast = 20.0;  // of 255: how much brighter the wall facing the sky must be
// Of 255: the mean change engraving makes just outside its glyphs, 3 times the 1.36 it reaches.
constexpr double kRingChange = 4.0;

TEST(TextRelief, EngravedLettersAreLitOnTheirLowerWallsByLightFromAbove) {
    const Rgba8Image coverage = render("white"), engraved = render("engraved"), plate = render("bare");
    ASSERT_FALSE(coverage.empty() || engraved.empty() || plate.empty());
    const EdgeLuma edges = edgeLuma(coverage, engraved);
    const double plateLuma = test::regionStats(plate, 20, 20, 220, 80).meanLuma;
    std::printf("engraved: upper edges %.1f, lower edges %.1f, plate %.1f (luma of 255; bound %.0f apart)\n",
                edges.upper, edges.lower, plateLuma, kWallContrast);
    EXPECT_GT(edges.lower - edges.upper, kWallContrast);
    EXPECT_LT(edges.upper, plateLuma);
    EXPECT_GT(edges.lower, plateLuma);
}

// An engraved letter is cut inside its glyph: the plate just around it (pixels the glyphs do not cover, within 3 of
// one they do) keeps its light, so the letter reads as one cut shape and not as outlined. Walls tilted by the
// field's slope on both sides of the edge changed that ring by a mean of 12.0 luma.
TEST(TextRelief, EngravedLettersChangeOnlyTheirGlyphs) {
    const Rgba8Image coverage = render("white"), engraved = render("engraved"), plate = render("bare");
    ASSERT_FALSE(coverage.empty() || engraved.empty() || plate.empty());
    constexpr int kRing = 3;
    double sum = 0.0;
    int ring = 0;
    for (int y = kRing; y < plate.height() - kRing; ++y) {
        for (int x = kRing; x < plate.width() - kRing; ++x) {
            if (coverage.at(x, y).r > 0) continue;
            bool near = false;
            for (int dy = -kRing; dy <= kRing && !near; ++dy) {
                for (int dx = -kRing; dx <= kRing && !near; ++dx) near = coverage.at(x + dx, y + dy).r > 0;
            }
            if (!near) continue;
            sum += std::abs(test::luma(engraved.at(x, y)) - test::luma(plate.at(x, y)));
            ++ring;
        }
    }
    const double mean = sum / std::max(ring, 1);
    std::printf("%d plate pixels within %d of the letters: mean luma change %.2f of 255 (bound %.1f)\n", ring, kRing,
                mean, kRingChange);
    EXPECT_GT(ring, 1000);
    EXPECT_LT(mean, kRingChange);
}

// The plaque sample turned so that the brushed plate's highlight lies on its engraved title (the snapshot case
// relief.plaque.turned): each letter, vertical strokes and all, must stay darker than the plate around it. The
// glyphs are placed as the text renderer places them: the title's lines centred in its frame, each glyph at its pen
// position by its atlas bearing, its coverage from the atlas.
TEST(TextRelief, EngravedLettersReadInTheTurnedPlaquesHighlight) {
    SnapshotRequest request;
    request.uiPath = test::sourcePath("samples/relief/plaque.xml");
    request.orientation = {30.0f, 15.0f, 0.0f};
    HeadlessScene scene = openHeadlessScene(request);
    ASSERT_TRUE(scene.ready()) << scene.error;
    const Rgba8Image image = test::drawOnce(scene);
    ASSERT_FALSE(image.empty());
    writePng(image, test::outputPath("render/text-relief-plaque-turned.png"));
    FrameDescription frame;
    UiInternals::prepareFrame(*scene.ui, {image.width(), image.height()}, 1.0f, frame);
    const TextRun* title = nullptr;
    for (const DrawCommand& command : frame.commands) {
        if (const auto* run = std::get_if<TextRun>(&command); run && run->text == "GLINT WORKS") title = run;
    }
    ASSERT_NE(title, nullptr);
    ASSERT_TRUE(title->relief.has_value());

    FontLibrary& fonts = *FontLibrary::shared();
    const ParagraphStyle style{static_cast<int>(std::lround(title->fontSize)), title->weight, title->maxLines,
                               title->lineHeight};
    const Paragraph paragraph = setParagraph(fonts, title->text, title->box.width, style);
    ASSERT_EQ(paragraph.lines.size(), 1u);
    const ShapedText& line = paragraph.lines[0].shaped;
    const float top = title->box.y + 0.5f * (title->box.height - paragraph.height());
    const float baseline =
        std::round(top + 0.5f * (paragraph.lineAdvance - (paragraph.ascent + paragraph.descent)) + paragraph.ascent);
    const float origin = std::round(title->box.x + 0.5f * (title->box.width - line.width));  // centred

    struct Box {
        int x = 0, y = 0;
        AtlasGlyph glyph;
    };
    std::vector<Box> boxes;
    Image<std::uint8_t> coverage(image.width(), image.height());  // every glyph's, in frame pixels
    for (const ShapedGlyph& g : line.glyphs) {
        const AtlasGlyph a = fonts.glyph(g.glyphIndex, line.pixelSize, line.weight);
        if (a.width == 0 || a.height == 0) continue;  // the space
        const Box box{static_cast<int>(origin + std::round(g.x)) + a.bearingX,
                      static_cast<int>(baseline + std::round(g.y)) - a.bearingY, a};
        for (int j = 0; j < a.height; ++j) {
            for (int i = 0; i < a.width; ++i) {
                std::uint8_t& c = coverage.at(box.x + i, box.y + j);
                c = std::max(c, fonts.atlas().at(a.x + i, a.y + j));
            }
        }
        boxes.push_back(box);
    }
    ASSERT_EQ(boxes.size(), 10u);

    // Per letter: the mean luma of its glyph's pixels (coverage of at least 1/2) against that of the plate its box
    // holds, grown by 3 pixels (no glyph's coverage there).
    constexpr int kAround = 3;
    constexpr double kLeastContrast = 12.0;  // of 255: half of the 23.9 the weakest letter, T, reaches
    const char* const letters = "GLINTWORKS";
    for (std::size_t n = 0; n < boxes.size(); ++n) {
        const Box& box = boxes[n];
        double glyphSum = 0, plateSum = 0;
        int glyphCount = 0, plateCount = 0;
        for (int y = box.y - kAround; y < box.y + box.glyph.height + kAround; ++y) {
            for (int x = box.x - kAround; x < box.x + box.glyph.width + kAround; ++x) {
                const bool inside = x >= box.x && y >= box.y && x < box.x + box.glyph.width &&
                                    y < box.y + box.glyph.height;
                const int c = coverage.at(x, y);
                if (inside && c >= 128) glyphSum += test::luma(image.at(x, y)), ++glyphCount;
                if (c == 0) plateSum += test::luma(image.at(x, y)), ++plateCount;
            }
        }
        const double glyph = glyphSum / std::max(glyphCount, 1), plate = plateSum / std::max(plateCount, 1);
        std::printf("%c: glyph luma %.1f over %d pixels, plate around it %.1f over %d: %.1f darker (bound %.0f)\n",
                    letters[n], glyph, glyphCount, plate, plateCount, plate - glyph, kLeastContrast);
        EXPECT_GT(glyphCount, 50);
        EXPECT_GT(plateCount, 50);
        EXPECT_GT(plate - glyph, kLeastContrast) << "letter " << letters[n];
    }
}

TEST(TextRelief, EmbossedLettersAreLitOnTheirUpperWallsByLightFromAbove) {
    const Rgba8Image coverage = render("white"), embossed = render("embossed");
    ASSERT_FALSE(coverage.empty() || embossed.empty());
    const EdgeLuma edges = edgeLuma(coverage, embossed);
    std::printf("embossed: upper edges %.1f, lower edges %.1f (luma of 255; bound %.0f apart)\n", edges.upper,
                edges.lower, kWallContrast);
    EXPECT_GT(edges.upper - edges.lower, kWallContrast);
}

// Beyond the reach of the letters' walls (the Gaussian that rounds them is 0.025 of the font size, 1.6 px here, and
// reaches 3 sigma) the relief pass leaves the plate exactly as it was drawn.
TEST(TextRelief, PlateAroundTheLettersIsUnchanged) {
    const Rgba8Image coverage = render("white"), engraved = render("engraved"), plate = render("bare");
    ASSERT_FALSE(coverage.empty() || engraved.empty() || plate.empty());
    constexpr int kReach = 7;
    const auto [largest, compared] = largestDifference(engraved, plate, [&](int x, int y) {
        if (x < kReach || y < kReach || x >= plate.width() - kReach || y >= plate.height() - kReach) return false;
        for (int dy = -kReach; dy <= kReach; ++dy) {
            for (int dx = -kReach; dx <= kReach; ++dx) {
                if (coverage.at(x + dx, y + dy).r > 0) return false;  // near the letters
            }
        }
        return true;
    });
    std::printf("%d plate pixels away from the letters: largest difference from the bare plate %d/255 (bound 0)\n",
                compared, largest);
    EXPECT_GT(compared, 1000);
    EXPECT_EQ(largest, 0);
}

// Letters too shallow to tilt the light (0.001 px) on a half-transparent plate: the relief pass adds the change the
// letters make, so the plate keeps its opacity there. Drawn over the plate instead, the letters would be the plate
// composited twice (three quarters opaque where the plate is half).
TEST(TextRelief, ShallowLettersOnATranslucentPlateLeaveItAsItWas) {
    const Rgba8Image coverage = render("white"), plate = render("bare", "3", 0.5f),
                     letters = render("engraved", "0.001", 0.5f);
    ASSERT_FALSE(coverage.empty() || plate.empty() || letters.empty());
    const auto [largest, compared] =
        largestDifference(letters, plate, [&](int x, int y) { return coverage.at(x, y).r >= 128; });  // on the letters
    std::printf("%d pixels on the letters: largest difference from the bare half-transparent plate %d/255 (bound 1)\n",
                compared, largest);
    EXPECT_GT(compared, 500);
    EXPECT_LE(largest, 1);
}

}  // namespace
}  // namespace glint
