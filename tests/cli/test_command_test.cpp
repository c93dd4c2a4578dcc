// glint test on a cases file of its own in a fresh folder: goldens made by --update, a pass, a failure against a
// changed golden with its report, a bad line, and --filter, each checked by its exact output.
#include <glint/ImageFile.h>

#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace glint {
namespace {

using test::ProgramRun;
using test::runGlint;

// A folder holding a small one-button UI and `cases` as cases.txt; returns the cases file's path.
std::string casesFolder(const std::string& name, const std::string& cases) {
    const std::filesystem::path folder = test::outputPath("cli/glint-test/" + name + "/cases.txt");
    std::filesystem::remove_all(folder.parent_path());
    std::filesystem::create_directories(folder.parent_path());
    std::ofstream(folder.parent_path() / "ui.xml")
        << "<ui width=\"96\" height=\"54\" background=\"#1b1e23\">\n"
           "  <lighting source=\"default\"/>\n"
           "  <column width=\"fill\" height=\"fill\" align=\"center\" padding=\"12\">\n"
           "    <button id=\"play\" material=\"chrome\" width=\"60\" height=\"24\" corner-radius=\"8\"/>\n"
           "  </column>\n"
           "</ui>\n";
    std::ofstream(folder) << cases;
    return folder.string();
}

std::string folderOf(const std::string& casesPath) {
    return std::filesystem::path(casesPath).parent_path().string();
}

TEST(GlintTest, UpdateMakesTheGoldensThenTheCasePasses) {
    const std::string cases = casesFolder("pass", "# one case\nbutton | ui.xml | default | 0,0,0 | -\n");
    const std::string golden = folderOf(cases) + "/goldens/button.png";
    const std::string output = " --output " + folderOf(cases) + "/out";

    ProgramRun run = runGlint("test " + cases + " --update" + output);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output, "updated button: created " + golden + "\n1 updated, 0 already identical, 0 failed\n");

    run = runGlint("test " + cases + " --update" + output);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output, "same    button: identical to " + golden + "\n0 updated, 1 already identical, 0 failed\n");

    run = runGlint("test " + cases + output);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output, "pass    button: largest difference 0/255, 0.0000% of pixels over 5/255 (allowed 0.1000%), "
                          "mean difference 0.000 0.000 0.000 /255 (allowed 0.500)\n1 passed, 0 failed\n");
}

// The golden moved by exactly 16/255 in every channel of every pixel (down where that would not clamp, else up):
// every number of the comparison is known.
TEST(GlintTest, AChangedGoldenFailsWithItsNumbersAndTheImagesInTheReport) {
    const std::string cases = casesFolder("fail", "button | ui.xml | default | 0,0,0 | -\n");
    const std::string folder = folderOf(cases);
    ASSERT_EQ(runGlint("test " + cases + " --update --output " + folder + "/out").exitCode, 0);
    Result<Rgba8Image> golden = readImage8(folder + "/goldens/button.png");
    ASSERT_TRUE(golden) << golden.error();
    Rgba8Image changed = golden.value();
    for (int y = 0; y < changed.height(); ++y) {
        for (int x = 0; x < changed.width(); ++x) {
            for (unsigned char* channel : {&changed.at(x, y).r, &changed.at(x, y).g, &changed.at(x, y).b}) {
                *channel = *channel >= 16 ? *channel - 16 : *channel + 16;
            }
        }
    }
    ASSERT_TRUE(writePng(changed, folder + "/goldens/button.png"));

    const ProgramRun run = runGlint("test " + cases + " --output " + folder + "/out");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_EQ(run.output,
              "FAIL    button: 100.0000% of pixels differ by more than 5/255; the mean difference of red exceeds "
              "0.500/255; the mean difference of green exceeds 0.500/255; the mean difference of blue exceeds "
              "0.500/255; largest difference 16/255, 100.0000% of pixels over 5/255 (allowed 0.1000%), mean "
              "difference 16.000 16.000 16.000 /255 (allowed 0.500)\n0 passed, 1 failed\nreport: " +
                  folder + "/out/index.html\n");
    for (const char* image : {"button.actual.png", "button.expected.png", "button.diff.png"}) {
        EXPECT_TRUE(std::filesystem::exists(folder + "/out/" + image)) << image;
    }
    std::ifstream report(folder + "/out/index.html");
    const std::string html((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
    EXPECT_NE(html.find("<img src=\"button.actual.png\"></td><td><img src=\"button.expected.png\"></td><td><img "
                        "src=\"button.diff.png\">"),
              std::string::npos)
        << html;
}

TEST(GlintTest, ABadLineIsNamedByLineAndColumnAndExitsTwo) {
    std::string cases =
        casesFolder("bad-orientation", "# a comment | with bars\nbutton | ui.xml | default | 0,x,0 | -\n");
    ProgramRun run = runGlint("test " + cases);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_EQ(run.output, "glint test: " + cases + ":2:29: orientation '0,x,0' is not yaw,pitch,roll in degrees\n");

    cases = casesFolder("bad-columns", "button | ui.xml | default | 0,0,0\n");
    run = runGlint("test " + cases);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_EQ(run.output, "glint test: " + cases +
                              ":1:1: 4 columns; a case has 5 (NAME | UI FILE | ENVIRONMENT | ORIENTATION | "
                              "ACTIONS), or 9 with MAX-DIFF | MAX-FRACTION | MAX-MEAN | REASON\n");

    cases = casesFolder("bad-time", "button | ui.xml | default | 0,0,0 | hover:play time:soon\n");
    run = runGlint("test " + cases);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_EQ(run.output,
              "glint test: " + cases + ":1:48: 'time:soon' is not time:SECONDS with a number from 0\n");

    cases = casesFolder("bad-fraction", "button | ui.xml | default | 0,0,0 | - | 5 | 2 | 0.5 | why\n");
    run = runGlint("test " + cases);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_EQ(run.output, "glint test: " + cases + ":1:45: MAX-FRACTION '2' is not a fraction from 0 to 1\n");

    cases = casesFolder("twice", "button | ui.xml | default | 0,0,0 | -\nbutton | ui.xml | default | 0,0,0 | -\n");
    run = runGlint("test " + cases);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_EQ(run.output, "glint test: " + cases + ":2:1: case 'button' is already on line 1\n");

    const std::string none = test::outputPath("cli/glint-test/none.txt");
    run = runGlint("test " + none);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_EQ(run.output, "glint test: " + none + ": cannot read the cases file\n");
}

TEST(GlintTest, FilterRunsOnlyTheMatchingCases) {
    const std::string cases = casesFolder("filter",
                                          "button | ui.xml | default | 0,0,0 | -\n"
                                          "button.hovered | ui.xml | default | 0,0,0 | hover:play\n");
    const std::string folder = folderOf(cases);
    ProgramRun run = runGlint("test " + cases + " --filter '*.hovered' --output " + folder + "/out");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_EQ(run.output, "FAIL    button.hovered: no golden " + folder +
                              "/goldens/button.hovered.png; run with --update to make it\n0 passed, 1 failed\n"
                              "report: " + folder + "/out/index.html\n");

    run = runGlint("test " + cases + " --filter 'slider*'");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_EQ(run.output, "glint test: no case of " + cases + " matches --filter 'slider*'\n");
}

}  // namespace
}  // namespace glint
