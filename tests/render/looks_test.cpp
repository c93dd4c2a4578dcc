// What a designer asked for and sees: a tinted brushed-metal plate shows its brushing, a slider's track grows with
// its height, a lift reads on a dark background, engraved letters read as filled shapes, and a label's letters stay
// within its frame's height.
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "pixel_stats.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace glint {
namespace {

Rgba8Image render(const std::string& markup, const std::string& name, const std::vector<std::string>& hover = {}) {
    HeadlessScene scene = test::openHeadlessScene(markup, name + ".xml");
    if (!scene.ready()) return {};
    for (const std::string& id : hover) EXPECT_TRUE(scene.ui->hover(id));
    Rgba8Image image = test::drawOnce(scene);
    if (!image.empty()) writePng(image, test::outputPath("render/looks-" + name + ".png"));
    return image;
}

// The mean over columns of the luma's standard deviation down each column: what stripes along x give.
double acrossTheBrush(const Rgba8Image& image, int x0, int y0, int x1, int y1) {
    double sum = 0.0;
    for (int x = x0; x < x1; ++x) sum += test::regionStats(image, x, y0, x + 1, y1).lumaStdDev;
    return sum / (x1 - x0);
}

TEST(Looks, ATintedBrushedPlateShowsItsBrushing) {
    const Rgba8Image image = render(R"(<ui width="260" height="200" background="#1c1f24" dither="false" bloom="0">
  <column material="brushed-metal" tint="#8c939c" width="220" height="160" corner-radius="12" bevel="flat" curvature="0"/>
</ui>)",
                                    "brushed-tinted");
    ASSERT_FALSE(image.empty());
    // Down a short run of each column of the face: the plate's own light changes little over 20 pixels, the
    // grooves (along x) change from one pixel to the next.
    const double across = acrossTheBrush(image, 40, 60, 180, 80);
    std::printf("tinted brushed plate: luma standard deviation across the brush over 20 pixels %.2f\n", across);
    EXPECT_GT(across, 2.0);
}

// The rows of `column` whose pixel differs from the background: the height of what is drawn there.
int drawnRows(const Rgba8Image& image, int column) {
    const Rgba8 ground = image.at(column, 0);
    int rows = 0;
    for (int y = 0; y < image.height(); ++y) {
        const Rgba8 p = image.at(column, y);
        rows += std::abs(p.r - ground.r) + std::abs(p.g - ground.g) + std::abs(p.b - ground.b) > 12;
    }
    return rows;
}

TEST(Looks, ASlidersTrackGrowsWithItsHeight) {
    const Rgba8Image image = render(R"(<ui width="420" height="140" background="#1c1f24" dither="false" bloom="0">
  <column padding="20" spacing="24">
    <slider value="0" width="360" height="28"/>
    <slider value="0" width="360" height="48"/>
  </column>
</ui>)",
                                    "slider-heights");
    ASSERT_FALSE(image.empty());
    // Far to the right of both knobs: only the tracks are there, one above the other.
    const int rows = drawnRows(image, 330);
    std::printf("tracks of sliders 28 and 48 high: %d rows drawn (half of each, 14 + 24, and their edges)\n", rows);
    EXPECT_GE(rows, 36);
    EXPECT_LE(rows, 42);
}

TEST(Looks, AHoverLiftReadsOnADarkBackground) {
    const std::string markup = R"(<ui width="240" height="120" background="#101215" dither="false" bloom="0">
  <stack width="fill" height="fill" align="center">
    <button id="b" width="180" height="64"><state name="hovered" lift="6"/></button>
  </stack>
</ui>)";
    const Rgba8Image flat = render(markup, "lift-flat");
    const Rgba8Image lifted = render(markup, "lift-hovered", {"b"});
    ASSERT_FALSE(flat.empty() || lifted.empty());
    const double before = test::regionStats(flat, 50, 40, 190, 80).meanLuma;
    const double after = test::regionStats(lifted, 50, 40, 190, 80).meanLuma;
    std::printf("button face luma %.1f flat, %.1f lifted by 6 over #101215\n", before, after);
    EXPECT_GT(after - before, 10.0);  // 20.5 reached
}

TEST(Looks, EngravedLettersAreDarkerThanThePlateTheyAreCutInto) {
    const std::string head = R"(<ui width="240" height="100" background="#000000" dither="false" bloom="0" legibility-guard="false">
  <column material="ceramic" width="240" height="100" padding="10" bevel="flat" curvature="0" corner-radius="0">
    <label text="HEH" font-size="64" )";
    const Rgba8Image engraved = render(head + R"(relief="engraved" relief-depth="3"/></column></ui>)", "engraved");
    const Rgba8Image bare = render(head + R"(color="#00000000"/></column></ui>)", "engraved-bare");
    ASSERT_FALSE(engraved.empty() || bare.empty());
    // The middle of the H's crossbar, inside the cut, away from its walls.
    int darker = 0, pixels = 0;
    for (int y = 0; y < engraved.height(); ++y) {
        for (int x = 0; x < engraved.width(); ++x) {
            const double cut = test::luma(engraved.at(x, y)), plate = test::luma(bare.at(x, y));
            if (cut < plate - 20.0) ++darker;
            ++pixels;
        }
    }
    std::printf("engraved HEH: %d of %d pixels more than 20 luma darker than the bare plate\n", darker, pixels);
    EXPECT_GT(darker, 1500);  // the letters' floors, not only their upper walls
}

TEST(Looks, AOneLineLabelsLettersAreCutAtItsFramesTopAndBottom) {
    // 48-pixel letters in a label 16 pixels tall at y 40: without the cut they reach some 20 pixels above and below.
    const Rgba8Image image = render(R"(<ui width="200" height="120" background="#000000" dither="false" bloom="0" legibility-guard="false">
  <column padding="40"><label text="Hg" font-size="48" height="16" color="#ffffff"/></column>
</ui>)",
                                    "label-cut");
    ASSERT_FALSE(image.empty());
    int inside = 0, outside = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            if (test::luma(image.at(x, y)) <= 8.0) continue;
            (y >= 40 && y < 56 ? inside : outside) += 1;
        }
    }
    std::printf("label 16 px tall with 48 px letters: %d lit pixels in its rows, %d above or below (bound 0)\n",
                inside, outside);
    EXPECT_GT(inside, 200);
    EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace glint
