// The one command-line reader every glint command uses (tools/glint/command_line.h): --help prints the command's
// usage, a mistake is named with the synopsis after it, --name=value is --name value, and snap's --data and --time.
#include <glint/ImageFile.h>

#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace glint {
namespace {

using test::ProgramRun;
using test::runGlint;

const std::string kSnapSynopsis = "usage: glint snap UI.xml -o OUT.png [options]\n";

std::string mistake(const std::string& command, const std::string& what, const std::string& synopsis) {
    return "glint " + command + ": " + what + "\n" + synopsis + "glint " + command + " --help says more\n";
}

TEST(CommandLine, EveryCommandPrintsItsUsageForHelp) {
    const std::pair<std::string, std::string> commands[] = {
        {"snap", kSnapSynopsis},
        {"bench", "usage: glint bench UI.xml [options]\n"},
        {"view", "usage: glint view UI.xml [options]\n"},
        {"record", "usage: glint record SOURCE -o DIR [options]\n"},
        {"calibrate", "usage: glint calibrate SOURCE -o camera.yml [options]\n"},
        {"bake", "usage: glint bake SOURCE -o DIR [options]\n"},
        {"lint", "usage: glint lint [--werror] [--contrast] UI.xml...\n"},
        {"fmt", "usage: glint fmt [--write | --check] UI.xml...\n"},
        {"schema", "usage: glint schema [--plugin PATH]...\n"},
    };
    for (const auto& [command, synopsis] : commands) {
        for (const std::string help : {" --help", " -h", " UI.xml °C --colour red --help"}) {
            const ProgramRun run = runGlint(command + help);
            EXPECT_EQ(run.exitCode, 0) << command << help << "\n" << run.output;
            EXPECT_EQ(run.output.substr(0, synopsis.size()), synopsis) << command << help;
        }
    }
    // snap's usage names every option it reads.
    const std::string snapHelp = runGlint("snap --help").output;
    for (const char* option : {"--size", "--scale", "--env", "--orientation ", "--orientation-source", "--data",
                               "--action", "--time", "--inspector", "--plugin ", "--no-plugins", "--plugin-dir-allow"}) {
        EXPECT_NE(snapHelp.find(option), std::string::npos) << option;
    }
}

// Each command's options and the plugin options it shares with the others read as one table: every option's
// description, and every line that carries one on, starts in the same column.
TEST(CommandLine, EachCommandsOptionsLineUpInOneColumn) {
    for (const std::string command : {"snap", "bench", "test", "view", "lint", "fmt", "record", "calibrate", "bake"}) {
        const std::string help = runGlint(command + " --help").output;
        std::set<std::size_t> columns;
        std::istringstream lines(help);
        for (std::string line; std::getline(lines, line);) {
            if (line.starts_with("  --") || line.starts_with("  -o ")) {
                // "  --size WxH   the window...": the description starts after the first run of two spaces.
                const std::size_t gap = line.find("  ", 2);
                ASSERT_NE(gap, std::string::npos) << command << ": " << line;
                columns.insert(line.find_first_not_of(' ', gap));
            } else if (line.starts_with("   ")) {
                columns.insert(line.find_first_not_of(' '));
            }
            EXPECT_LE(line.size(), 100u) << command << ": " << line;
        }
        EXPECT_EQ(columns.size(), 1u) << command << " --help:\n" << help;
    }
    EXPECT_EQ(runGlint("lint --help").output,
              "usage: glint lint [--werror] [--contrast] UI.xml...\n"
              "  check UI files as the runtime loads them and print their diagnostics, and warn about rows and\n"
              "  columns whose children run past their edge at the UI's declared size\n"
              "  --werror                   fail on warnings too\n"
              "  --contrast                 draw each UI headless in its environment and warn at each text under\n"
              "                             4.5:1 against what is behind it (what the legibility guard tones or\n"
              "                             backs)\n"
              "  --plugin PATH              load the plugin library PATH first; an <import plugin> of its name\n"
              "                             takes it (repeatable)\n"
              "  --no-plugins               refuse every <import plugin> (the UI loads no library)\n"
              "  --plugin-dir-allow DIR     load imported plugins only from DIR (repeatable)\n");
    const std::string usage = runGlint("--help").output;
    EXPECT_NE(usage.find("snap, bench, test, view, lint and fmt take --plugin PATH, --no-plugins and "
                         "--plugin-dir-allow DIR:\nmarkup that imports a plugin loads native code (docs/embedding.md).\n"),
              std::string::npos) << usage;
}

TEST(CommandLine, MistakesAreNamedWithTheSynopsis) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    const std::string out = " -o " + test::outputPath("cli/never.png");
    const std::pair<std::string, std::string> cases[] = {
        {"snap " + ui + " 21 °C" + out, "unexpected argument '21'"},
        {"snap " + ui + out + " °C", "unexpected argument '°C'"},
        {"snap" + out, "missing argument UI.xml"},
        {"snap " + ui, "missing option -o OUT.png"},
        {"snap " + ui + out + " --colour red", "unknown option '--colour'"},
        {"snap " + ui + out + " --colour=red", "unknown option '--colour'"},
        {"snap " + ui + out + " --size", "option '--size' needs a value"},
        {"snap " + ui + out + " --inspector=yes", "option '--inspector' takes no value"},
        {"snap " + ui + out + " --time soon", "--time 'soon' is not a number of seconds from 0"},
        {"snap " + ui + out + " --time=-1", "--time '-1' is not a number of seconds from 0"},
    };
    for (const auto& [arguments, what] : cases) {
        const ProgramRun run = runGlint(arguments);
        EXPECT_EQ(run.exitCode, 2) << arguments;
        EXPECT_EQ(run.output, mistake("snap", what, kSnapSynopsis)) << arguments;
    }
    EXPECT_EQ(runGlint("schema extra").output, mistake("schema", "unexpected argument 'extra'", "usage: glint schema [--plugin PATH]...\n"));
    EXPECT_EQ(runGlint("lint").output,
              mistake("lint", "missing argument UI.xml", "usage: glint lint [--werror] [--contrast] UI.xml...\n"));
    EXPECT_EQ(runGlint("fmt --write --check " + ui).output,
              mistake("fmt", "--write and --check are alternatives; give one",
                      "usage: glint fmt [--write | --check] UI.xml...\n"));
    EXPECT_EQ(runGlint("calibrate frames:x -o c.yml --camera side").output,
              mistake("calibrate", "--camera 'side' is not 'front' or 'back'",
                      "usage: glint calibrate SOURCE -o camera.yml [options]\n"));
    EXPECT_EQ(runGlint("calibrate frames:x -o c.yml --capture first").output,
              mistake("calibrate", "--capture 'first' is not a number in 0..100000",
                      "usage: glint calibrate SOURCE -o camera.yml [options]\n"));
    EXPECT_EQ(runGlint("record default -o d --count 0").output,
              mistake("record", "--count '0' is not a number in 1..100000", "usage: glint record SOURCE -o DIR [options]\n"));
    EXPECT_EQ(runGlint("view " + ui + " --frames soon").output,
              mistake("view", "--frames 'soon' is not a number in 1..1000000000", "usage: glint view UI.xml [options]\n"));
    EXPECT_EQ(runGlint("bench " + ui + " --frames 0").output,
              mistake("bench", "--frames '0' is not a number in 1..100000", "usage: glint bench UI.xml [options]\n"));
}

// --name=value reads as --name value: the same frame.
TEST(CommandLine, AnOptionTakesItsValueAfterAnEqualsSign) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    const std::string spaced = test::outputPath("cli/options-spaced.png"), joined = test::outputPath("cli/options-joined.png");
    ASSERT_EQ(runGlint("snap " + ui + " -o " + spaced + " --size 160x90 --action hover:play").exitCode, 0);
    const ProgramRun run = runGlint("snap " + ui + " --output=" + joined + " --size=160x90 --action=hover:play");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Result<Rgba8Image> a = readImage8(spaced), b = readImage8(joined);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a.value().width(), 160);
    ASSERT_EQ(b.value().width(), 160);
    EXPECT_EQ(std::memcmp(a.value().data(), b.value().data(), sizeof(Rgba8) * 160 * 90), 0);
}

// A column whose opacity follows data through a one-second linear transition.
std::string fadingUi() {
    const std::string ui = test::outputPath("cli/fading.xml");
    std::ofstream(ui) << "<ui width=\"60\" height=\"40\">\n"
                         "  <data>\n    <value name=\"panel.opacity\" type=\"number\" default=\"1\"/>\n"
                         "    <value name=\"panel.title\" type=\"text\" default=\"hi\"/>\n  </data>\n"
                         "  <column id=\"fader\" material=\"gold\" width=\"fill\" height=\"fill\" opacity=\"{panel.opacity}\">\n"
                         "    <transition property=\"opacity\" duration=\"1s\" easing=\"linear\"/>\n  </column>\n"
                         "</ui>\n";
    return ui;
}

Rgba8 centreOf(const std::string& ui, const std::string& name, const std::string& options) {
    const std::string out = test::outputPath("cli/" + name + ".png");
    const ProgramRun run = runGlint("snap " + ui + " -o " + out + options);
    EXPECT_EQ(run.exitCode, 0) << options << "\n" << run.output;
    const Result<Rgba8Image> image = readImage8(out);
    if (!image) return {};
    return image.value().at(30, 20);
}

int sum(Rgba8 c) { return c.r + c.g + c.b; }

// --time T draws the frame T seconds after the data and the actions, with no orientation source: a fade set by
// --data is part way at 0.5 s, not begun at 0 and done at 1 s (as without --time).
TEST(CommandLine, SnapTimeShowsATransitionPartWay) {
    const std::string ui = fadingUi();
    const Rgba8 shown = centreOf(ui, "fade-before", "");
    const Rgba8 begun = centreOf(ui, "fade-0", " --data panel.opacity=0 --time 0");
    const Rgba8 halfway = centreOf(ui, "fade-half", " --data panel.opacity=0 --time 0.5");
    const Rgba8 done = centreOf(ui, "fade-1", " --data panel.opacity=0 --time 1");
    const Rgba8 settled = centreOf(ui, "fade-settled", " --data panel.opacity=0");
    std::printf("centre pixel sum: before %d, at 0 s %d, 0.5 s %d, 1 s %d, settled %d\n", sum(shown), sum(begun),
                sum(halfway), sum(done), sum(settled));
    EXPECT_EQ(sum(begun), sum(shown));
    EXPECT_EQ(sum(done), sum(settled));
    EXPECT_NE(sum(shown), sum(settled)) << "the data changed nothing";
    EXPECT_GT(std::abs(sum(halfway) - sum(shown)), 15);
    EXPECT_GT(std::abs(sum(halfway) - sum(settled)), 15);
    EXPECT_EQ(sum(halfway) > sum(shown), sum(settled) > sum(shown)) << "0.5 s is not between the ends";
}

TEST(CommandLine, SnapDataIsTypedAsDeclared) {
    const std::string ui = fadingUi(), out = " -o " + test::outputPath("cli/never.png");
    const std::pair<std::string, std::string> cases[] = {
        {" --data panel.opacity", "--data 'panel.opacity' is not PATH=VALUE"},
        {" --data panel.opacty=0", "--data 'panel.opacty=0': no data 'panel.opacty' is declared; did you mean "
                                   "'panel.opacity'?"},
        {" --data panel.opacity=half", "--data 'panel.opacity=half': 'half' is not a number ('panel.opacity' is "
                                       "declared a number)"},
    };
    for (const auto& [options, what] : cases) {
        const ProgramRun run = runGlint("snap " + ui + out + options);
        EXPECT_EQ(run.exitCode, 1) << options;
        EXPECT_EQ(run.output, "glint snap: " + what + "\n") << options;
    }
    EXPECT_EQ(runGlint("snap " + ui + " -o " + test::outputPath("cli/titled.png") + " --data panel.title=21 °C").exitCode,
              2) << "an unquoted space splits the value";
    const ProgramRun quoted =
        runGlint("snap " + ui + " -o " + test::outputPath("cli/titled.png") + " '--data=panel.title=21 °C'");
    EXPECT_EQ(quoted.exitCode, 0) << quoted.output;
}

// An action's id gets a did-you-mean from the UI's ids.
TEST(CommandLine, AnActionIdGetsADidYouMean) {
    const std::string ui = test::outputPath("cli/action-ids.xml");
    std::ofstream(ui) << "<ui width=\"120\" height=\"100\">\n  <scroll-view id=\"tracks\" height=\"100\">\n"
                         "    <button id=\"play\" text=\"1\"/>\n    <label id=\"title\" text=\"t\"/>\n  </scroll-view>\n</ui>\n";
    const std::string out = " -o " + test::outputPath("cli/never.png");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action scroll:trax=0,-10").output,
              "glint snap: no widget with id 'trax'; did you mean 'tracks'?\n");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action hover:paly").output,
              "glint snap: no widget with id 'paly'; did you mean 'play'?\n");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action focus:plya").output,
              "glint snap: no widget with id 'plya'; did you mean 'play'?\n");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action focus:title").output,
              "glint snap: widget 'title' takes no keyboard focus\n");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action press:zzz").output, "glint snap: no widget with id 'zzz'\n");
}

}  // namespace
}  // namespace glint
