// The commands' plugin options as a user types them: --plugin, --no-plugins and --plugin-dir-allow, and a plugin's
// element checked and drawn by glint lint and glint snap.
#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace glint {
namespace {

using test::ProgramRun;
using test::runGlint;

const std::string kMeters = GLINT_METERS_PLUGIN;

TEST(CliPlugins, LintChecksAPluginsAttributesWithADidYouMean) {
    const std::string ui = test::outputPath("cli/plugin-typo.xml");
    std::ofstream(ui) << "<ui>\n  <import plugin=\"" << kMeters
                      << "\"/>\n  <level-meter segmnts=\"3\" value=\"2\"/>\n</ui>\n";
    const ProgramRun run = runGlint("lint " + ui);
    std::printf("%s", run.output.c_str());
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(
        run.output.find(ui + ":3:16: error: unknown attribute 'segmnts' on <level-meter>; did you mean 'segments'?"),
        std::string::npos);
    EXPECT_NE(run.output.find(ui + ":3:35: error: invalid value '2' for 'value': expected a number from 0 to 1"),
              std::string::npos);
}

TEST(CliPlugins, APluginGivenOnTheCommandLineSatisfiesTheImportOfItsName) {
    const ProgramRun run = runGlint("lint " + test::sourcePath("samples/embed/player.xml") + " --plugin " + kMeters);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output, "");
}

TEST(CliPlugins, APluginThatDoesNotLoadIsNamedAndExitsOne) {
    const ProgramRun run = runGlint("snap " + test::sourcePath("samples/embed/player.xml") + " -o " +
                                    test::outputPath("cli/never.png") + " --plugin nowhere.so");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.output, "glint snap: --plugin: plugin 'nowhere' (nowhere.so): cannot load the library: ./nowhere.so: "
                          "cannot open shared object file: No such file or directory\n");
}

TEST(CliPlugins, NoPluginsRefusesTheImportAtItsPlace) {
    const std::string ui = test::sourcePath("samples/embed/player.xml");
    const ProgramRun run = runGlint("lint --no-plugins " + ui);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find(ui + ":7:19: error: plugin 'meters' not loaded: this program refuses plugin imports"),
              std::string::npos) << run.output;
}

TEST(CliPlugins, PluginDirAllowRefusesALibraryFromAnotherFolder) {
    const std::string ui = test::outputPath("cli/plugin-elsewhere.xml");
    std::ofstream(ui) << "<ui><import plugin=\"" << kMeters << "\"/></ui>\n";
    const ProgramRun run = runGlint("lint --plugin-dir-allow /usr/lib/glint-plugins " + ui);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find(ui + ":1:21: error: plugin '" + kMeters + "' not loaded: '" + kMeters +
                              "' is outside the folders plugins may load from (/usr/lib/glint-plugins)"),
              std::string::npos) << run.output;
    const std::string folder = std::filesystem::path(kMeters).parent_path().string();
    EXPECT_EQ(runGlint("lint --plugin-dir-allow " + folder + " " + ui).exitCode, 0);
}

TEST(CliPlugins, SnapDrawsThePluginsWidgetWithItsSampleData) {
    const std::string out = test::outputPath("cli/player-with-meters.png");
    std::remove(out.c_str());
    const ProgramRun run =
        runGlint("snap " + test::sourcePath("samples/embed/player.xml") + " -o " + out + " --plugin " + kMeters);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(std::filesystem::is_regular_file(out));
}

// A --plugin whose type takes the name of a markup element that is no widget: glint schema refuses it (its XSD would
// declare <repeat> twice), glint lint refuses the UI at its start, both in the words the builder uses for a widget.
TEST(CliPlugins, APluginTypeNamedLikeAMarkupElementIsRefusedBySchemaAndLint) {
    const std::string plugin = GLINT_RESERVED_NAME_PLUGIN;
    const ProgramRun schema = runGlint("schema --plugin " + plugin);
    EXPECT_EQ(schema.exitCode, 1);
    EXPECT_EQ(schema.output, "glint schema: --plugin: widget type 'repeat': <repeat> is a built-in element\n");
    const std::string ui = test::outputPath("cli/reserved-name.xml");
    std::ofstream(ui) << "<ui>\n  <label/>\n</ui>\n";
    const ProgramRun lint = runGlint("lint " + ui + " --plugin " + plugin);
    EXPECT_EQ(lint.exitCode, 1);
    EXPECT_EQ(lint.output, ui + ":1:1: error: widget type 'repeat': <repeat> is a built-in element\n <ui>\n ^\n");
}

// glint schema --plugin declares the plugin's element with its declared properties, so that xmllint validates a
// UI's use of it as it does a built-in widget's.
TEST(CliPlugins, SchemaWithAPluginValidatesItsElementsAttributes) {
    const ProgramRun schema = runGlint("schema --plugin " + kMeters);
    ASSERT_EQ(schema.exitCode, 0) << schema.output;
    EXPECT_NE(schema.output.find("<xs:element name=\"level-meter\">"), std::string::npos);
    if (std::string(GLINT_XMLLINT).empty()) GTEST_SKIP() << "xmllint not found";
    const std::string xsd = test::outputPath("cli/glint-with-meters.xsd");
    std::ofstream(xsd) << schema.output;
    const std::string good = test::outputPath("cli/meter-good.xml"), bad = test::outputPath("cli/meter-bad.xml");
    std::ofstream(good) << "<ui><level-meter segments=\"12\" accent=\"#ffb347\" value=\"{player.volume}\"/></ui>\n";
    std::ofstream(bad) << "<ui><level-meter segments=\"100\" acent=\"#ffb347\"/></ui>\n";
    const std::string xmllint = std::string(GLINT_XMLLINT) + " --noout --schema " + xsd + " ";
    EXPECT_EQ(std::system((xmllint + good + " 2>/dev/null").c_str()), 0);
    EXPECT_NE(std::system((xmllint + bad + " 2>/dev/null").c_str()), 0);
    const ProgramRun plain = runGlint("schema");
    EXPECT_EQ(plain.output.find("level-meter"), std::string::npos);
}

}  // namespace
}  // namespace glint
