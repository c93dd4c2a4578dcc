// Plugins through the public API: loading a library (Plugin::load), importing it from markup (<import plugin>),
// and each way either fails, by its exact message at the import's line and column.
#include <glint/Plugin.h>
#include <glint/Ui.h>

#include "markup/src/schema.h"
#include "widgets/properties.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

const std::string kMeters = GLINT_METERS_PLUGIN;

// A folder of its own for each test, holding the UI files it writes.
class PluginTest : public ::testing::Test {
protected:
    void SetUp() override {
        const char* test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        folder_ = fs::path(GLINT_TEST_OUTPUT_DIR) / "plugins" / test;
        fs::remove_all(folder_);
        fs::create_directories(folder_);
        ::unsetenv("GLINT_PLUGIN_PATH");
    }
    void TearDown() override { ::unsetenv("GLINT_PLUGIN_PATH"); }

    std::string path(const std::string& name) const { return (folder_ / name).string(); }

    // The one diagnostic of loading `markup` as ui.xml in the test's folder, as "LINE:COLUMN: MESSAGE".
    std::string onlyDiagnostic(const std::string& markup, const PluginImports& imports = {},
                               const WidgetRegistry& types = {}) const {
        UiLoadResult loaded = Ui::loadString(markup, path("ui.xml"), types, imports);
        EXPECT_EQ(loaded.diagnostics.size(), 1u);
        if (loaded.diagnostics.empty()) return "(none)";
        const Diagnostic& d = loaded.diagnostics.front();
        return std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message;
    }

    fs::path folder_;
};

TEST_F(PluginTest, LoadsTheMetersLibraryWithItsTypeMaterialsAndSampleData) {
    Result<Plugin> plugin = Plugin::load(kMeters);
    ASSERT_TRUE(plugin) << plugin.error();
    EXPECT_EQ(plugin.value().name(), "meters");
    ASSERT_EQ(plugin.value().widgetTypes().size(), 1u);
    EXPECT_EQ(plugin.value().widgetTypes().front().element(), "level-meter");
    ASSERT_EQ(plugin.value().materials().size(), 1u);
    EXPECT_NE(plugin.value().materials().front().find("name=\"meter-pad\""), std::string::npos);
    ASSERT_EQ(plugin.value().sampleData().size(), 1u);
    EXPECT_EQ(plugin.value().sampleData().front(), std::make_pair(std::string("player.volume"), std::string("0.6")));
    EXPECT_TRUE(plugin.value().warnings().empty());
}

TEST_F(PluginTest, AnImportByPathRelativeToTheFileBringsTheTypeAndItsMaterial) {
    fs::copy_file(kMeters, path("meters.so"));
    UiLoadResult loaded = Ui::loadString(R"(<ui><import plugin="meters"/>
  <level-meter id="m" value="0.5" segments="8"/><button material="meter-pad"/></ui>)", path("ui.xml"));
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    ASSERT_TRUE(loaded.ui);
    ASSERT_EQ(loaded.ui->plugins().size(), 1u);
    EXPECT_EQ(loaded.ui->plugins().front().path(), path("meters.so"));
    EXPECT_EQ(loaded.ui->property("m", "segments").value(), "8");
}

TEST_F(PluginTest, GlintPluginPathIsSearchedAfterTheFilesFolder) {
    ::setenv("GLINT_PLUGIN_PATH", (folder_ / "none").c_str(), 1);
    ::setenv("GLINT_PLUGIN_PATH", ("/nonexistent:" + fs::path(kMeters).parent_path().string()).c_str(), 1);
    UiLoadResult loaded = Ui::loadString(R"(<ui><import plugin="meters"/><level-meter/></ui>)", path("ui.xml"));
    ASSERT_TRUE(loaded.ui);
    EXPECT_EQ(loaded.ui->plugins().front().path(), (fs::path(kMeters).parent_path() / "meters.so").string());
}

TEST_F(PluginTest, ANameFoundNowhereListsThePlacesLooked) {
    ::setenv("GLINT_PLUGIN_PATH", "/opt/a:/opt/b", 1);
    EXPECT_EQ(onlyDiagnostic("<ui>\n  <import plugin=\"gauge\"/>\n</ui>"),
              "2:19: plugin 'gauge' not found: no gauge.so or libgauge.so in " + folder_.string() +
                  ", /opt/a, /opt/b, " GLINT_INSTALLED_PLUGIN_DIR);
}

TEST_F(PluginTest, AFileThatIsNoLibraryGivesTheLoadersMessage) {
    std::ofstream(path("fake.so")) << std::string(80, 'x') << "\n";  // longer than an ELF header
    EXPECT_EQ(onlyDiagnostic("<ui><import plugin=\"fake\"/></ui>"),
              "1:21: plugin 'fake' (" + path("fake.so") + "): cannot load the library: " + path("fake.so") +
                  ": invalid ELF header");
}

TEST_F(PluginTest, ALibraryWithoutTheEntryPointIsNoPlugin) {
    EXPECT_EQ(onlyDiagnostic(std::string("<ui><import plugin=\"") + GLINT_NO_ENTRY_PLUGIN + "\"/></ui>"),
              std::string("1:21: plugin 'no_entry_plugin' (") + GLINT_NO_ENTRY_PLUGIN +
                  "): not a Glint plugin: it has no glint_plugin_v1 entry point");
}

TEST_F(PluginTest, AnAbiMismatchNamesBothVersions) {
    const Result<Plugin> loaded = Plugin::load(GLINT_ABI_MISMATCH_PLUGIN);
    ASSERT_FALSE(loaded);
    EXPECT_EQ(loaded.error(), std::string("plugin 'abi_mismatch_plugin' (") + GLINT_ABI_MISMATCH_PLUGIN +
                                  "): built against Glint ABI 0.2, but this is Glint 0.1.0 (ABI 0.1): rebuild it "
                                  "against this Glint");
    EXPECT_EQ(GLINT_ABI_VERSION, 1) << "the expected message above names ABI 0.1";
}

TEST_F(PluginTest, ATypeNamedLikeABuiltInIsARegistrationError) {
    EXPECT_EQ(onlyDiagnostic(std::string("<ui><import plugin=\"") + GLINT_BUILTIN_CLASH_PLUGIN + "\"/></ui>"),
              std::string("1:21: plugin 'builtin_clash_plugin' (") + GLINT_BUILTIN_CLASH_PLUGIN +
                  "): widget type 'slider': <slider> is a built-in element");
}

// Every element the markup knows is reserved, widget or not, taken from the schema's element table and the widgets'
// (elementNames), so an element added to either is covered: a built-in widget's name is refused by the type's
// builder as the plugin registers it, any other element's (<repeat>, <item>, <animation>) at the import, in the
// same words.
TEST_F(PluginTest, EveryBuiltInElementNameIsRefusedToAPluginInOneForm) {
    const auto registering = [](const std::string& element) {
        return Plugin::define("reserved", [&](PluginRegistrar& registrar) {
            registrar.widgetType(
                WidgetType::Builder(element).draw([](const WidgetInstance&, WidgetCanvas&) {}).build());
        });
    };
    // What the import of a plugin registering `element` says.
    const auto importing = [&](const std::string& element) {
        Result<Plugin> plugin = registering(element);
        if (!plugin) return "registration: " + plugin.error();
        return onlyDiagnostic("<ui><import plugin=\"reserved\"/></ui>", {.loaded = {plugin.value()}});
    };
    for (const std::string_view name : markup::elementNames()) {
        const std::string element(name), refused = "widget type '" + element + "': <" + element + "> is a built-in element";
        const std::string expected = widgetKindFromElement(element) ? "registration: plugin 'reserved': " + refused
                                                                    : "1:21: plugin 'reserved': " + refused;
        EXPECT_EQ(importing(element), expected);
    }
    EXPECT_GE(markup::elementNames().size(), 38u);
    EXPECT_EQ(importing("list-view"), "registration: plugin 'reserved': widget type 'list-view': <list-view> is a built-in element");
    EXPECT_EQ(importing("text-field"), "registration: plugin 'reserved': widget type 'text-field': <text-field> is a built-in element");
    EXPECT_EQ(importing("pages"), "registration: plugin 'reserved': widget type 'pages': <pages> is a built-in element");
    EXPECT_EQ(importing("repeat"), "1:21: plugin 'reserved': widget type 'repeat': <repeat> is a built-in element");
    EXPECT_EQ(importing("item"), "1:21: plugin 'reserved': widget type 'item': <item> is a built-in element");
    EXPECT_EQ(importing("animation"), "1:21: plugin 'reserved': widget type 'animation': <animation> is a built-in element");
    EXPECT_EQ(importing("list"), "1:21: plugin 'reserved': widget type 'list': <list> is a built-in element");
}

// A program's own type under a markup element's name is refused where the UI loads.
TEST_F(PluginTest, AProgramsTypeNamedLikeAMarkupElementIsRefused) {
    WidgetRegistry types;
    types.add(WidgetType::Builder("repeat").draw([](const WidgetInstance&, WidgetCanvas&) {}).build().value());
    EXPECT_EQ(onlyDiagnostic("<ui>\n  <label/>\n</ui>", {}, types),
              "1:1: widget type 'repeat': <repeat> is a built-in element");
}

// What a failed import would have provided is not reported use by use: the widgets and the style that name its
// element are one note at the import. An unknown element near a known one is a typo, reported as ever.
TEST_F(PluginTest, TheUsesOfWhatAFailedImportWouldHaveProvidedAreOneNoteAtTheImport) {
    const std::string markup = "<ui>\n"
                               "  <import plugin=\"meterz\"/>\n"
                               "  <style selector=\"level-meter\" segments=\"12\"/>\n"
                               "  <column>\n"
                               "    <level-meter id=\"a\" value=\"0.2\"/>\n"
                               "    <labl text=\"x\"/>\n"
                               "    <row><level-meter value=\"0.5\"><state name=\"hovered\" value=\"0.9\"/></level-meter></row>\n"
                               "    <peak-light/>\n"
                               "  </column>\n"
                               "</ui>\n";
    UiLoadResult loaded = Ui::loadString(markup, path("ui.xml"));
    std::vector<std::string> lines;
    for (const Diagnostic& d : loaded.diagnostics) {
        lines.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + ": " +
                        (d.severity == Severity::Note ? "note: " : "error: ") + d.message);
    }
    EXPECT_EQ(lines, (std::vector<std::string>{
                         "2:19: error: plugin 'meterz' not found: no meterz.so or libmeterz.so in " + folder_.string() +
                             ", " GLINT_INSTALLED_PLUGIN_DIR,
                         "2:19: note: 4 uses of elements the plugin would have provided are not checked "
                         "(<level-meter>, <peak-light>)",
                         "6:5: error: unknown element <labl>; did you mean <label>?"}));
    // Two failed imports: the note is at the first, for both.
    UiLoadResult twice = Ui::loadString("<ui>\n  <import plugin=\"meterz\"/>\n  <import plugin=\"gaugez\"/>\n"
                                        "  <level-meter/>\n</ui>\n", path("ui.xml"));
    ASSERT_EQ(twice.diagnostics.size(), 3u);
    EXPECT_EQ(twice.diagnostics[1].line, 2);
    EXPECT_EQ(twice.diagnostics[1].message, "1 use of elements the plugins would have provided is not checked (<level-meter>)");
    // With every import loaded, an unknown element is an error at its place.
    EXPECT_EQ(onlyDiagnostic("<ui>\n  <peak-light/>\n</ui>"), "2:3: unknown element <peak-light>");
}

TEST_F(PluginTest, TwoPluginsRegisteringOneElementAreRefusedAtTheSecondImport) {
    EXPECT_EQ(onlyDiagnostic("<ui>\n  <import plugin=\"" + kMeters + "\"/>\n  <import plugin=\"" +
                             GLINT_GAUGES_PLUGIN + "\"/>\n</ui>"),
              "3:19: plugin 'gauges_plugin' registers <level-meter>, which plugin 'meters' registers too");
}

TEST_F(PluginTest, APluginRegisteringAnElementOfTheProgramIsRefused) {
    WidgetRegistry program;
    ASSERT_TRUE(program.add(WidgetType::Builder("level-meter")
                                .draw([](const WidgetInstance&, WidgetCanvas&) {})
                                .build()
                                .value()));
    EXPECT_EQ(onlyDiagnostic("<ui><import plugin=\"" + kMeters + "\"/></ui>", {}, program),
              "1:21: plugin 'meters' registers <level-meter>, which the program registers too");
}

TEST_F(PluginTest, AProgramMayRefuseEveryImport) {
    EXPECT_EQ(onlyDiagnostic("<ui><import plugin=\"" + kMeters + "\"/></ui>", {.allowed = false}),
              "1:21: plugin '" + kMeters + "' not loaded: this program refuses plugin imports");
}

TEST_F(PluginTest, AProgramMayAllowOnlyListedFolders) {
    fs::copy_file(kMeters, path("meters.so"));
    EXPECT_EQ(onlyDiagnostic("<ui><import plugin=\"meters\"/></ui>", {.folders = {"/usr/lib/glint-plugins"}}),
              "1:21: plugin 'meters' not loaded: '" + path("meters.so") +
                  "' is outside the folders plugins may load from (/usr/lib/glint-plugins)");
    UiLoadResult allowed = Ui::loadString("<ui><import plugin=\"meters\"/></ui>", path("ui.xml"), {},
                                          {.folders = {folder_.string()}});
    EXPECT_TRUE(allowed.ui);
}

TEST_F(PluginTest, APluginTheProgramLoadedSatisfiesAnImportOfItsNameEvenWhenImportsAreRefused) {
    Result<Plugin> meters = Plugin::load(kMeters);
    ASSERT_TRUE(meters);
    UiLoadResult loaded = Ui::loadString("<ui><import plugin=\"meters\"/><level-meter/></ui>", path("ui.xml"), {},
                                         {.allowed = false, .loaded = {meters.value()}});
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    EXPECT_TRUE(loaded.ui);
}

TEST_F(PluginTest, AFolderEveryUserMayWriteLoadsWithAWarning) {
    fs::copy_file(kMeters, path("meters.so"));
    ASSERT_EQ(::chmod(folder_.c_str(), 0777), 0);
    UiLoadResult loaded = Ui::loadString("<ui><import plugin=\"meters\"/></ui>", path("ui.xml"));
    ASSERT_TRUE(loaded.ui);
    ASSERT_EQ(loaded.diagnostics.size(), 1u);
    EXPECT_EQ(loaded.diagnostics.front().severity, Severity::Warning);
    EXPECT_EQ(loaded.diagnostics.front().message,
              "plugin 'meters' (" + path("meters.so") + "): its folder '" + fs::canonical(folder_).string() +
                  "' may be written by every user, who could replace the code it runs");
}

// A library another user owns (not root) loads with a warning too: it needs a test run by root, which may give the
// file away.
TEST_F(PluginTest, ALibraryAnotherUserOwnsLoadsWithAWarning) {
    fs::copy_file(kMeters, path("meters.so"));
    constexpr uid_t kNobody = 65534;
    if (::chown(path("meters.so").c_str(), kNobody, static_cast<gid_t>(-1)) != 0) {
        GTEST_SKIP() << "only root may give a file to another user";
    }
    UiLoadResult loaded = Ui::loadString("<ui><import plugin=\"meters\"/></ui>", path("ui.xml"));
    ASSERT_TRUE(loaded.ui);
    ASSERT_EQ(loaded.diagnostics.size(), 1u);
    EXPECT_EQ(loaded.diagnostics.front().severity, Severity::Warning);
    EXPECT_EQ(loaded.diagnostics.front().message,
              "plugin 'meters' (" + path("meters.so") + "): the library '" + fs::canonical(path("meters.so")).string() +
                  "' belongs to another user (uid 65534), who could replace the code it runs");
}

TEST_F(PluginTest, AnImportInsideAWidgetIsMisplaced) {
    EXPECT_EQ(onlyDiagnostic("<ui><column><import plugin=\"meters\"/></column></ui>"),
              "1:13: <import> belongs at the top of <ui> or of a fragment");
}

TEST_F(PluginTest, AnImportWithoutItsPluginAttributeSaysSo) {
    EXPECT_EQ(onlyDiagnostic("<ui><import/></ui>"), "1:5: missing required attribute 'plugin' on <import>");
}

TEST_F(PluginTest, AFragmentsImportResolvesAgainstTheFragmentAndOneImportedTwiceIsTakenOnce) {
    fs::create_directories(folder_ / "parts");
    fs::copy_file(kMeters, path("parts/meters.so"));
    std::ofstream(path("parts/meter.xml")) << "<ui-fragment><import plugin=\"meters\"/><level-meter/></ui-fragment>";
    UiLoadResult loaded =
        Ui::loadString(R"(<ui><import plugin="parts/meters.so"/><include src="parts/meter.xml"/></ui>)", path("ui.xml"));
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    ASSERT_TRUE(loaded.ui);
    EXPECT_EQ(loaded.ui->plugins().size(), 1u);
}

TEST_F(PluginTest, ReloadImportsAgainWithoutCallingTheTypesClashes) {
    fs::copy_file(kMeters, path("meters.so"));
    std::ofstream(path("ui.xml")) << "<ui><import plugin=\"meters\"/><level-meter id=\"m\"/></ui>";
    UiLoadResult loaded = Ui::loadFile(path("ui.xml"));
    ASSERT_TRUE(loaded.ui);
    const std::vector<Diagnostic> reloaded = loaded.ui->reload();
    for (const Diagnostic& d : reloaded) ADD_FAILURE() << formatDiagnostic(d);
    EXPECT_TRUE(loaded.ui->frameOf("m"));
}

TEST_F(PluginTest, ADefinedPluginReportsItsRegistrationMistake) {
    const Result<Plugin> twice = Plugin::define("twice", [](PluginRegistrar& registrar) {
        for (int i = 0; i < 2; ++i) {
            registrar.widgetType(WidgetType::Builder("pad").draw([](const WidgetInstance&, WidgetCanvas&) {}).build());
        }
    });
    ASSERT_FALSE(twice);
    EXPECT_EQ(twice.error(), "plugin 'twice': registers <pad> twice");
}

// glint view's reload of a rebuilt plugin: the new library loads from a fresh copy (the loader would give the
// library already loaded from that path back), the UI is rebuilt with its types, and the data stays.
TEST_F(PluginTest, AReloadTakesARebuiltLibraryFromAFreshCopyAndKeepsTheData) {
    fs::copy_file(kMeters, path("meters.so"));
    std::ofstream(path("ui.xml")) << "<ui><import plugin=\"meters\"/>"
                                     "<data><value name=\"v\" type=\"number\" default=\"0.1\"/></data>"
                                     "<level-meter id=\"m\" value=\"{v}\"/></ui>";
    UiLoadResult loaded = Ui::loadFile(path("ui.xml"));
    ASSERT_TRUE(loaded.ui);
    Ui& ui = *loaded.ui;
    const std::vector<std::string>& files = ui.sourceFiles();
    EXPECT_NE(std::find(files.begin(), files.end(), path("meters.so")), files.end()) << "the library is watched";
    EXPECT_EQ(ui.property("m", "segments").value(), "10");
    ASSERT_TRUE(ui.setData("v", 0.4));

    EXPECT_TRUE(ui.reload().empty());
    EXPECT_EQ(ui.property("m", "segments").value(), "10") << "an unchanged library is taken as loaded";

    // Replaced as a linker replaces its output, by a new file: the loaded one's pages stay as they were.
    fs::copy_file(GLINT_METERS_V2_PLUGIN, path("meters.so.new"));
    fs::last_write_time(path("meters.so.new"), fs::last_write_time(path("meters.so")) + std::chrono::seconds(2));
    fs::rename(path("meters.so.new"), path("meters.so"));
    for (const Diagnostic& d : ui.reload()) ADD_FAILURE() << formatDiagnostic(d);
    EXPECT_EQ(ui.property("m", "segments").value(), "16") << "the rebuilt library's type";
    EXPECT_EQ(std::get<double>(ui.data("v").value()), 0.4) << "the data outlives the reload";
    EXPECT_EQ(ui.plugins().front().path(), path("meters.so")) << "named by its own path, not the copy's";
}

}  // namespace
}  // namespace glint
