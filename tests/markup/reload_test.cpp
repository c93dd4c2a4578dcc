// Live editing: Ui::reload() swaps in the edited file when it compiles, keeps the data model and the handlers,
// and keeps the running tree when it does not; Ui::sourceFiles() names what to watch for edits.
#include "markup_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace glint {
namespace {

const char* kFirst = R"(<ui>
  <data><value name="player.volume" type="number" default="0.5"/></data>
  <slider id="volume" value="{player.volume}" on-change="changed"/>
</ui>)";

TEST(Reload, GoodEditReplacesTheTreeAndKeepsModelValuesObserversAndHandlers) {
    const auto folder = test::scratchFolder("reload-good");
    const std::string path = test::writeText(folder / "ui.xml", kFirst);
    UiLoadResult loaded = Ui::loadFile(path);
    ASSERT_TRUE(loaded.ui) << test::printed(loaded.diagnostics);
    Ui& ui = *loaded.ui;
    int handled = 0, observed = 0;
    UiInternals::tree(ui).behaviour.handlers->registerHandler("changed", [&](const Event&) { ++handled; });
    UiInternals::tree(ui).behaviour.model->observe("player.volume", [&](const DataValue&) { ++observed; });
    applyUserInput(UiInternals::tree(ui), test::widgetById(UiInternals::tree(ui).root, "volume"), "value", 0.9f);

    test::writeText(folder / "ui.xml", R"(<ui>
  <data>
    <value name="player.volume" type="number" default="0.1"/>
    <value name="player.balance" type="number" default="0.5"/>
  </data>
  <column>
    <slider id="volume" width="300" value="{player.volume}" on-change="changed"/>
    <slider id="balance" value="{player.balance}"/>
  </column>
</ui>)");
    const std::vector<Diagnostic> diagnostics = ui.reload();
    EXPECT_TRUE(diagnostics.empty()) << test::printed(diagnostics);
    Widget& volume = test::widgetById(UiInternals::tree(ui).root, "volume");
    EXPECT_FLOAT_EQ(volume.width.value, 300.0f);                  // the edit took effect
    EXPECT_NEAR(volume.value, 0.9f, 1e-6f);                       // the user's value survived it
    // A new value starts at its default.
    EXPECT_FLOAT_EQ(test::widgetById(UiInternals::tree(ui).root, "balance").value, 0.5f);
    applyUserInput(UiInternals::tree(ui), volume, "value", 0.2f);
    EXPECT_EQ(handled, 2);
    EXPECT_EQ(observed, 2);
    // The old tree's bindings let go of the model: only the new slider follows it.
    UiInternals::tree(ui).behaviour.model->set("player.volume", 0.4);
    EXPECT_FLOAT_EQ(volume.value, 0.4f);
}

TEST(Reload, BadEditKeepsThePreviousTreeRunningAndReturnsEveryError) {
    const auto folder = test::scratchFolder("reload-bad");
    const std::string path = test::writeText(folder / "ui.xml", kFirst);
    UiLoadResult loaded = Ui::loadFile(path);
    ASSERT_TRUE(loaded.ui);
    const Widget* before = &test::widgetById(UiInternals::tree(*loaded.ui).root, "volume");
    test::writeText(folder / "ui.xml", "<ui>\n  <slider value=\"{player.volum}\"/>\n  <buton/>\n</ui>\n");
    const std::vector<Diagnostic> diagnostics = loaded.ui->reload();
    EXPECT_EQ(test::printed(diagnostics),
              path + ":2:19: error: binding to undeclared data 'player.volum'; declare it in <data> with <value "
                     "name=\"player.volum\" type=\"...\"/>\n"
                     "   <slider value=\"{player.volum}\"/>\n"
                     "                   ^\n" +
                  path + ":3:3: error: unknown element <buton>; did you mean <button>?\n   <buton/>\n   ^\n");
    EXPECT_EQ(&test::widgetById(UiInternals::tree(*loaded.ui).root, "volume"), before);
    UiInternals::tree(*loaded.ui).behaviour.model->set("player.volume", 0.7);
    EXPECT_FLOAT_EQ(before->value, 0.7f);  // still bound and running

    std::filesystem::remove(path);
    const std::vector<Diagnostic> missing = loaded.ui->reload();
    EXPECT_EQ(test::printed(missing), path + ": error: cannot open UI file\n");
    EXPECT_EQ(&test::widgetById(UiInternals::tree(*loaded.ui).root, "volume"), before);
}

// What a live editor watches: every file the UI was built from, wherever in the tree it is named.
TEST(Reload, SourceFilesAreTheMarkupItsIncludesPicturesModelsMaterialMapsAndProbe) {
    const auto folder = test::scratchFolder("reload-source-files");
    // The compiler checks only that named files exist; what is in them is the renderer's and the lighting's.
    for (const char* name : {"probe.hdr", "parts/bumps.png", "cover.png", "teapot.obj"}) test::writeText(folder / name, "");
    test::writeText(folder / "parts/panel.xml", R"(<ui-fragment>
  <materials><material name="bumpy" extends="plastic" bump-map="bumps.png"/></materials>
</ui-fragment>)");
    const std::string path = test::writeText(folder / "ui.xml", R"(<ui>
  <lighting source="probe.hdr"/>
  <include src="parts/panel.xml"/>
  <column>
    <image src="cover.png" width="64" height="64"/>
    <model src="teapot.obj" material="bumpy" width="64" height="64"/>
    <image src="cover.png" width="32" height="32"/>
  </column>
</ui>)");
    UiLoadResult loaded = Ui::loadFile(path);
    ASSERT_TRUE(loaded.ui) << test::printed(loaded.diagnostics);
    const auto in = [&folder](const char* name) { return (folder / name).string(); };
    EXPECT_EQ(loaded.ui->sourceFiles(), (std::vector<std::string>{path, in("parts/panel.xml"), in("cover.png"),
                                                                   in("teapot.obj"), in("parts/bumps.png"),
                                                                   in("probe.hdr")}));

    // A reload that fails keeps the running tree's files and adds what it looked for, so that creating the
    // missing include is an edit the editor sees.
    test::writeText(folder / "ui.xml", "<ui>\n  <include src=\"parts/new.xml\"/>\n</ui>\n");
    EXPECT_TRUE(hasErrors(loaded.ui->reload()));
    const std::vector<std::string>& files = loaded.ui->sourceFiles();
    EXPECT_NE(std::find(files.begin(), files.end(), in("parts/new.xml")), files.end());
    EXPECT_NE(std::find(files.begin(), files.end(), in("cover.png")), files.end());

    // A good reload gives the new tree's files only.
    test::writeText(folder / "parts/new.xml", "<ui-fragment><label text=\"new\"/></ui-fragment>");
    EXPECT_FALSE(hasErrors(loaded.ui->reload()));
    EXPECT_EQ(loaded.ui->sourceFiles(), (std::vector<std::string>{path, in("parts/new.xml")}));
}

}  // namespace
}  // namespace glint
