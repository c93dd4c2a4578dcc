// Runs the glint program as a user would and checks its exit code and what it prints.
#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>

namespace glint {
namespace {

using test::ProgramRun;
using test::runGlint;

int countLinesContaining(const std::string& text, const std::string& needle) {
    int count = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++count;
    return count;
}

TEST(Cli, SnapWritesAPng) {
    const std::string out = test::outputPath("cli/first-button.png");
    std::remove(out.c_str());
    const ProgramRun run = runGlint("snap " + test::sourcePath("samples/first-button/first-button.xml") + " -o " + out +
                             " --size 160x90 --orientation 10,-5,2");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    std::ifstream png(out, std::ios::binary);
    char magic[4] = {};
    png.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << run.output;
}

// glint lint --contrast draws the UI and warns at each text under 4.5:1 against what is behind it, saying what the
// legibility guard does: moves the tone where that reaches 4.5:1, else backs the letters; an opted-out text is named
// too, and text with enough contrast is not.
TEST(Cli, LintContrastWarnsAtEachTextTheGuardHasToToneOrBack) {
    const std::string ui = test::outputPath("cli/contrast.xml");
    std::ofstream(ui) << "<ui width=\"400\" height=\"200\" background=\"#c8c8c8\" bloom=\"0\">\n"
                         "  <column padding=\"10\" spacing=\"8\">\n"
                         "    <label text=\"White on pale\" color=\"#ffffff\"/>\n"
                         "    <label text=\"Grey on pale\" color=\"#909090\"/>\n"
                         "    <label text=\"Black on pale\" color=\"#000000\"/>\n"
                         "    <label text=\"Opted out\" color=\"#ffffff\" legibility-guard=\"false\"/>\n"
                         "  </column>\n"
                         "</ui>\n";
    const ProgramRun plain = runGlint("lint " + ui);
    EXPECT_EQ(plain.exitCode, 0) << plain.output;
    EXPECT_EQ(plain.output, "");
    const ProgramRun run = runGlint("lint --contrast " + ui);
    std::printf("%s", run.output.c_str());
    EXPECT_EQ(run.exitCode, 0) << "a contrast warning failed the lint";
    EXPECT_EQ(countLinesContaining(run.output, ": warning: contrast "), 3);
    const std::string behind = " against what is drawn behind it (mean luminance 0.576), under 4.5:1: ";
    EXPECT_EQ(countLinesContaining(run.output, ui + ":3:5: warning: contrast 1.68:1 of the text 'White on pale' "
                                               "(#ffffff)" + behind + "the legibility guard draws a shadow at 68% "
                                               "behind its letters\n"),
              1);
    EXPECT_EQ(countLinesContaining(run.output, ui + ":4:5: warning: contrast 1.90:1 of the text 'Grey on pale' "
                                               "(#909090)" + behind + "the legibility guard draws it in #545454, "
                                               "which has 4.50:1\n"),
              1);
    EXPECT_EQ(countLinesContaining(run.output, "Black on pale"), 0);
    EXPECT_EQ(countLinesContaining(run.output, ui + ":6:5: warning: contrast 1.68:1 of the text 'Opted out' (#ffffff)" +
                                                   behind + "legibility-guard=\"false\" on it leaves it so\n"),
              1);
    EXPECT_EQ(runGlint("lint --werror --contrast " + ui).exitCode, 1);
}

// glint lint --contrast knows glass variants: white text on clear glass over a pale backdrop is warned at, and the
// warning names the glass's missing veil; the same text on regular glass is not, the glass having veiled itself.
TEST(Cli, LintContrastNamesTheGlassVariantBeneathAText) {
    const std::string ui = test::outputPath("cli/contrast-glass.xml");
    std::ofstream(ui) << "<ui width=\"400\" height=\"200\" bloom=\"0\">\n"
                         "  <row width=\"fill\" height=\"fill\" padding=\"20\" spacing=\"20\" background=\"#e8e8e8\">\n"
                         "    <glass-panel variant=\"clear\" width=\"fill\" height=\"fill\" align=\"center\">\n"
                         "      <label text=\"On clear\" color=\"#ffffff\"/>\n"
                         "    </glass-panel>\n"
                         "    <glass-panel variant=\"regular\" width=\"fill\" height=\"fill\" align=\"center\">\n"
                         "      <label text=\"On regular\" color=\"#ffffff\"/>\n"
                         "    </glass-panel>\n"
                         "  </row>\n"
                         "</ui>\n";
    const ProgramRun run = runGlint("lint --contrast " + ui);
    std::printf("%s", run.output.c_str());
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(countLinesContaining(run.output, ui + ":4:7: warning: contrast "), 1);
    EXPECT_EQ(countLinesContaining(run.output, "; the clear glass beneath has no veil (variant=\"regular\" veils it "
                                               "for its text)\n"),
              1);
    EXPECT_EQ(countLinesContaining(run.output, "On regular"), 0);
}

TEST(Cli, MalformedUiGivesOneErrorLineAndExitOne) {
    const std::string ui = test::outputPath("cli/malformed.xml");
    std::ofstream(ui) << "<ui>\n  <row>\n    <button material=\"chrome\">\n  </row>\n</ui>\n";
    const ProgramRun run = runGlint("snap " + ui + " -o " + test::outputPath("cli/never.png"));
    std::printf("%s", run.output.c_str());
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(countLinesContaining(run.output, ": error: "), 1);
    EXPECT_NE(run.output.find(ui + ":4:3: error: closing tag </row> does not match <button>"), std::string::npos);
}

// An include fragment is linted for everything it can be checked for alone; what needs the including file is
// named in one note instead of reported.
TEST(Cli, LintChecksAFragmentAlone) {
    const std::string fragment = test::outputPath("cli/fragment.xml");
    std::ofstream(fragment) << "<ui-fragment>\n"
                               "  <material name=\"brass\" extends=\"gold\"/>\n"
                               "  <style selector=\".primary\" opacity=\"0.5\"/>\n"
                               "  <slider value=\"{player.volume}\" material=\"rubber\"/>\n"
                               "  <Card/>\n"
                               "  <buton/>\n"
                               "  <label font-size=\"huge\"/>\n"
                               "</ui-fragment>\n";
    const ProgramRun run = runGlint("lint " + fragment);
    std::printf("%s", run.output.c_str());
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(countLinesContaining(run.output, ": error: "), 2);
    EXPECT_NE(run.output.find(fragment + ":6:3: error: unknown element <buton>"), std::string::npos);
    EXPECT_NE(run.output.find(fragment + ":7:21: error: invalid value 'huge' for 'font-size'"), std::string::npos);
    EXPECT_NE(run.output.find(fragment + ":1:1: note: checked alone; left to the file that includes it: material "
                                         "'rubber', data 'player.volume', component <Card>, what style '.primary' "
                                         "matches"),
              std::string::npos);

    // The shipped fragment is clean alone, and a <ui> is still checked as the runtime loads it.
    const ProgramRun rows = runGlint("lint " + test::sourcePath("samples/settings/parts/setting-rows.xml"));
    EXPECT_EQ(rows.exitCode, 0) << rows.output;
    const ProgramRun settings = runGlint("lint " + test::sourcePath("samples/settings/settings.xml"));
    EXPECT_EQ(settings.exitCode, 0) << settings.output;
    EXPECT_EQ(settings.output, "");
}

TEST(Cli, AnImageWithoutItsPictureIsAWarningAtItsPlace) {
    const std::string ui = test::outputPath("cli/pictures.xml");
    std::ofstream(ui) << "<ui width=\"80\" height=\"40\">\n  <row>\n    <image material=\"gold\" width=\"40\"/>\n"
                         "    <image src=\"nope.png\" width=\"40\"/>\n  </row>\n</ui>\n";
    const std::string missingSrc = ui + ":3:5: warning: missing attribute 'src' on <image>: it draws no picture";
    const std::string notFound = ui + ":4:17: warning: image 'nope.png' not found";

    const ProgramRun lint = runGlint("lint " + ui);
    std::printf("%s", lint.output.c_str());
    EXPECT_EQ(lint.exitCode, 0) << "a warning failed the lint";
    EXPECT_EQ(countLinesContaining(lint.output, missingSrc), 1);
    EXPECT_EQ(countLinesContaining(lint.output, notFound), 1);
    EXPECT_EQ(runGlint("lint --werror " + ui).exitCode, 1);

    // The snapshot is still taken, and what is drawn without the picture says where the picture was named.
    const ProgramRun snap = runGlint("snap " + ui + " -o " + test::outputPath("cli/pictures.png"));
    std::printf("%s", snap.output.c_str());
    EXPECT_EQ(snap.exitCode, 0);
    EXPECT_EQ(countLinesContaining(snap.output, missingSrc), 1);
    EXPECT_EQ(countLinesContaining(snap.output, "glint: " + ui + ":4:17: cannot read image"), 1);
    EXPECT_EQ(countLinesContaining(snap.output, "cannot read image ''"), 0);
}

TEST(Cli, UnusableEnvironmentIsNamedAndExitsOne) {
    const std::string corrupt = test::outputPath("cli/corrupt.hdr");
    std::ofstream(corrupt) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 8\ngarbage";
    for (const std::string& env : {std::string("no-such-probe.hdr"), corrupt}) {
        const ProgramRun run = runGlint("snap " + test::sourcePath("samples/first-button/first-button.xml") + " -o " +
                                 test::outputPath("cli/never.png") + " --env " + env);
        std::printf("%s", run.output.c_str());
        EXPECT_EQ(run.exitCode, 1);
        EXPECT_NE(run.output.find(env), std::string::npos) << "the error does not name " << env;
    }
}

TEST(Cli, BadOptionsAreNamed) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    EXPECT_NE(runGlint("snap " + ui + " -o x.png --size 0x10").output.find("--size"), std::string::npos);
    EXPECT_NE(runGlint("snap " + ui + " -o x.png --orientation 1,2").output.find("--orientation"), std::string::npos);
    EXPECT_NE(runGlint("snap " + ui + " -o x.png --colour red").output.find("unknown option '--colour'"),
              std::string::npos);
    EXPECT_EQ(runGlint("frobnicate").exitCode, 2);
}

// An action finds its widget by id as Ui::press and Ui::hover do, and says what it could not reach.
TEST(Cli, AnActionNamesTheWidgetItCannotReach) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    const ProgramRun misspelt =
        runGlint("snap " + ui + " -o " + test::outputPath("cli/never.png") + " --action press:plya");
    EXPECT_EQ(misspelt.exitCode, 1);
    EXPECT_EQ(misspelt.output, "glint snap: no widget with id 'plya'; did you mean 'play'?\n");
}

// A row whose children need more width than the frame gives it is a warning at its element naming the pixels it is
// short; the frame is still drawn. At a size that fits, or wrapping, nothing is said.
TEST(Cli, SnapWarnsAboutARowItsChildrenRunPast) {
    const std::string ui = test::outputPath("cli/overflow.xml");
    std::ofstream(ui) << "<ui width=\"600\" height=\"60\">\n  <row id=\"controls\" width=\"fill\" padding=\"10\">\n"
                         "    <button width=\"160\"/><button width=\"160\"/><button width=\"160\"/>\n  </row>\n</ui>\n";
    const std::string out = test::outputPath("cli/overflow.png");
    const ProgramRun narrow = runGlint("snap " + ui + " -o " + out + " --size 400x60");
    EXPECT_EQ(narrow.exitCode, 0);
    const std::string warning = ui + ":2:3: warning: <row id=\"controls\"> is 380 pixels wide inside its padding, and "
                                     "its children need 480: they run 100 pixels past its edge (wrap=\"true\" or a "
                                     "<scroll-view> would show them)\n"
                                     "   <row id=\"controls\" width=\"fill\" padding=\"10\">\n"
                                     "   ^\n";
    EXPECT_EQ(narrow.output.substr(0, warning.size() + 6), warning + "wrote ") << narrow.output;
    const ProgramRun wide = runGlint("snap " + ui + " -o " + out);
    EXPECT_EQ(wide.output.find("warning"), std::string::npos) << wide.output;
    std::ofstream(ui) << "<ui width=\"600\" height=\"60\">\n  <row id=\"controls\" width=\"fill\" wrap=\"true\">\n"
                         "    <button width=\"160\"/><button width=\"160\"/><button width=\"160\"/>\n  </row>\n</ui>\n";
    const ProgramRun wrapped = runGlint("snap " + ui + " -o " + out + " --size 400x60");
    EXPECT_EQ(wrapped.output.find("warning"), std::string::npos) << wrapped.output;
}

// glint lint lays a UI out at its declared size and warns about a row or column its children run past, at the
// element, as snap does at the size it draws; --werror fails on it. A UI that fits says nothing.
TEST(Cli, LintWarnsAboutOverflowAtTheDeclaredSize) {
    const std::string ui = test::outputPath("cli/lint-overflow.xml");
    std::ofstream(ui) << "<ui width=\"400\" height=\"200\">\n  <column width=\"fill\">\n"
                         "    <row id=\"controls\" width=\"fill\" spacing=\"10\">\n"
                         "      <button width=\"160\"/><button width=\"160\"/><button width=\"160\"/>\n"
                         "    </row>\n  </column>\n</ui>\n";
    const ProgramRun run = runGlint("lint " + ui);
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.output, ui + ":3:5: warning: <row id=\"controls\"> is 400 pixels wide inside its padding, and its "
                               "children need 500: they run 100 pixels past its edge (wrap=\"true\" or a <scroll-view> "
                               "would show them)\n"
                               "     <row id=\"controls\" width=\"fill\" spacing=\"10\">\n"
                               "     ^\n");
    EXPECT_EQ(runGlint("lint --werror " + ui).exitCode, 1);
    for (const char* sample : {"samples/dashboard/dashboard.xml", "samples/settings/settings.xml",
                               "samples/showcase/showcase.xml"}) {
        const ProgramRun clean = runGlint("lint " + test::sourcePath(sample));
        EXPECT_EQ(clean.output, "") << sample;
    }
}

// glint bench draws the frames it is asked for and prints their times; what it cannot use is named.
TEST(Cli, BenchTimesTheFramesItIsAskedFor) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    const ProgramRun run = runGlint("bench " + ui + " --size 160x90 --frames 3 --action hover:play");
    std::printf("%s", run.output.c_str());
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("at 160x90 on headless EGL"), std::string::npos);
    EXPECT_NE(run.output.find("3 frames: median "), std::string::npos);
    EXPECT_NE(run.output.find(" frames/s"), std::string::npos);

    const ProgramRun badCount = runGlint("bench " + ui + " --frames 0");
    EXPECT_EQ(badCount.exitCode, 2);
    EXPECT_NE(badCount.output.find("--frames '0'"), std::string::npos) << badCount.output;
    const ProgramRun missing = runGlint("bench " + test::outputPath("cli/no-such-ui.xml"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.output.find("no-such-ui.xml"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace glint
