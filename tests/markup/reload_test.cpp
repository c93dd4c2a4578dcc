// Live editing: Ui::reload() swaps in the edited file when it compiles, keeps the data model and the handlers,
// and keeps the running tree when it does not.
#include "markup_test_support.h"

#include <gtest/gtest.h>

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
    ui.tree().behaviour.handlers->registerHandler("changed", [&](const Event&) { ++handled; });
    ui.tree().behaviour.model->observe("player.volume", [&](const DataValue&) { ++observed; });
    applyUserInput(ui.tree(), test::widgetById(ui.tree().root, "volume"), "value", 0.9f);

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
    Widget& volume = test::widgetById(ui.tree().root, "volume");
    EXPECT_FLOAT_EQ(volume.width.value, 300.0f);                  // the edit took effect
    EXPECT_NEAR(volume.value, 0.9f, 1e-6f);                       // the user's value survived it
    EXPECT_FLOAT_EQ(test::widgetById(ui.tree().root, "balance").value, 0.5f);  // a new value starts at its default
    applyUserInput(ui.tree(), volume, "value", 0.2f);
    EXPECT_EQ(handled, 2);
    EXPECT_EQ(observed, 2);
    // The old tree's bindings let go of the model: only the new slider follows it.
    ui.tree().behaviour.model->set("player.volume", 0.4);
    EXPECT_FLOAT_EQ(volume.value, 0.4f);
}

TEST(Reload, BadEditKeepsThePreviousTreeRunningAndReturnsEveryError) {
    const auto folder = test::scratchFolder("reload-bad");
    const std::string path = test::writeText(folder / "ui.xml", kFirst);
    UiLoadResult loaded = Ui::loadFile(path);
    ASSERT_TRUE(loaded.ui);
    const Widget* before = &test::widgetById(loaded.ui->tree().root, "volume");
    test::writeText(folder / "ui.xml", "<ui>\n  <slider value=\"{player.volum}\"/>\n  <buton/>\n</ui>\n");
    const std::vector<Diagnostic> diagnostics = loaded.ui->reload();
    EXPECT_EQ(test::printed(diagnostics),
              path + ":2:18: error: binding to undeclared data 'player.volum'; declare it in <data> with <value "
                     "name=\"player.volum\" type=\"...\"/>\n"
                     "   <slider value=\"{player.volum}\"/>\n"
                     "                  ^\n" +
                  path + ":3:3: error: unknown element <buton>; did you mean <button>?\n   <buton/>\n   ^\n");
    EXPECT_EQ(&test::widgetById(loaded.ui->tree().root, "volume"), before);
    loaded.ui->tree().behaviour.model->set("player.volume", 0.7);
    EXPECT_FLOAT_EQ(before->value, 0.7f);  // still bound and running

    std::filesystem::remove(path);
    const std::vector<Diagnostic> missing = loaded.ui->reload();
    EXPECT_EQ(test::printed(missing), path + ": error: cannot open UI file\n");
    EXPECT_EQ(&test::widgetById(loaded.ui->tree().root, "volume"), before);
}

}  // namespace
}  // namespace glint
