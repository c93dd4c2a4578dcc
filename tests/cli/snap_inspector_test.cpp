// glint snap --inspector: the lighting maps drawn over the frame are the maps the UI is lit with, pixel for
// pixel as the CPU preview draws them (within tone mapping and dither).
#include <glint/Lighting.h>

#include "io/png_image.h"
#include "lighting/map_preview.h"
#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

namespace glint {
namespace {

TEST(CliInspector, SnapDrawsTheMapsTheUiIsLitWith) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    const std::string plain = test::outputPath("cli/inspector-off.png"), inspected = test::outputPath("cli/inspector-on.png");
    ASSERT_EQ(test::runGlint("snap " + ui + " -o " + plain + " --size 640x360").exitCode, 0);
    const test::ProgramRun run = test::runGlint("snap " + ui + " -o " + inspected + " --size 640x360 --inspector");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Result<Rgba8Image> off = readImage8(plain), on = readImage8(inspected);
    ASSERT_TRUE(off && on);

    // The sample's lighting is the default studio with the default map sizes.
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().build();
    ASSERT_TRUE(lighting) << lighting.error();
    const Rgba8Image expected = previewMaps(*lighting.value()->maps());
    const int top = on.value().height() - expected.height();
    int largest = 0, compared = 0, changed = 0;
    for (int y = 0; y < expected.height(); ++y) {
        for (int x = 0; x < expected.width(); ++x) {
            const Rgba8 e = expected.at(x, y), a = on.value().at(x, y + top), before = off.value().at(x, y + top);
            changed += (std::abs(a.r - before.r) + std::abs(a.g - before.g) + std::abs(a.b - before.b)) > 12;
            // The highlight tone map compresses above 0.8 linear (sRGB ~231): compare below it.
            if (std::max({e.r, e.g, e.b}) > 225) continue;
            largest = std::max({largest, std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b)});
            ++compared;
        }
    }
    std::printf("inspector %dx%d: %d pixels compared, largest difference %d/255 (bound 3), %d pixels changed\n",
                expected.width(), expected.height(), compared, largest, changed);
    EXPECT_LE(largest, 3);
    EXPECT_GT(compared, expected.width() * expected.height() / 2);
    EXPECT_GT(changed, expected.width() * expected.height() / 4) << "the inspector drew nothing over the frame";
}

TEST(CliInspector, SnapNamesTheFrameBudgetsStepForGlass) {
    const std::string ui = test::outputPath("cli/frame-budget.xml");
    std::FILE* file = std::fopen(ui.c_str(), "w");
    ASSERT_NE(file, nullptr);
    std::fputs("<ui width=\"160\" height=\"90\" frame-budget=\"16ms\"><glass-panel width=\"80\" height=\"40\"/></ui>\n", file);
    std::fclose(file);
    const std::string image = test::outputPath("cli/frame-budget.png");
    const test::ProgramRun run = test::runGlint("snap " + ui + " -o " + image + " --inspector");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    // One snapshot is one frame, measured by no one: glass is at the top of the ladder.
    EXPECT_NE(run.output.find("inspector: glass: step 0 of 3, full (frame budget 16.0 ms)"), std::string::npos) << run.output;
    const test::ProgramRun plain = test::runGlint("snap " + ui + " -o " + image);
    EXPECT_EQ(plain.output.find("inspector:"), std::string::npos) << plain.output;
}

}  // namespace
}  // namespace glint
