// <include>: fragments splice into the including file; their diagnostics name the included file and the chain
// of includes that led there; missing files and cycles are errors at the src attribute.
#include "markup/include_expander.h"
#include "markup/ui_compiler.h"
#include "markup_test_support.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(Include, FragmentSplicesWidgetsAndDefinitionsResolvedFromTheIncludingFolder) {
    const auto folder = test::scratchFolder("include-splices");
    test::writeText(folder / "parts/cards.xml", R"(<ui-fragment>
  <materials><material name="brass" extends="gold" roughness="0.3"/></materials>
  <component name="Card"><param name="title"/><label text="{title}"/></component>
  <include src="more/extra.xml"/>
</ui-fragment>)");
    test::writeText(folder / "parts/more/extra.xml", "<ui-fragment><button id=\"extra\" material=\"brass\"/></ui-fragment>");
    const std::string main = test::writeText(folder / "main.xml", R"(<ui>
  <include src="parts/cards.xml"/>
  <column><Card title="Audio"/></column>
</ui>)");
    const UiLoadResult result = Ui::loadFile(main);
    ASSERT_TRUE(result.ui) << test::printed(result.diagnostics);
    const Widget& root = UiInternals::tree(*result.ui).root;
    ASSERT_EQ(root.children.size(), 2u);
    EXPECT_EQ(root.children[0]->id, "extra");
    EXPECT_EQ(root.children[0]->materialName, "brass");
    EXPECT_FLOAT_EQ(root.children[0]->material.roughness, 0.3f);
    EXPECT_EQ(root.children[1]->children.at(0)->text, "Audio");
}

TEST(Include, ErrorInAnIncludedFileNamesItAndTheIncludeChain) {
    const auto folder = test::scratchFolder("include-chain");
    test::writeText(folder / "parts/outer.xml", "<ui-fragment>\n  <include src=\"inner.xml\"/>\n</ui-fragment>\n");
    test::writeText(folder / "parts/inner.xml", "<ui-fragment>\n  <buton/>\n</ui-fragment>\n");
    const std::string main = test::writeText(folder / "main.xml", "<ui>\n  <include src=\"parts/outer.xml\"/>\n</ui>\n");
    const UiLoadResult result = Ui::loadFile(main);
    EXPECT_FALSE(result.ui);
    ASSERT_EQ(result.diagnostics.size(), 1u);
    const std::string dir = folder.string();
    EXPECT_EQ(result.diagnostics[0].includeChain,
              (std::vector<std::string>{dir + "/main.xml:2:3", dir + "/parts/outer.xml:2:3"}));
    EXPECT_EQ(test::printed(result.diagnostics),
              dir + "/parts/inner.xml:2:3: error: unknown element <buton>; did you mean <button>?\n"
                    "   <buton/>\n"
                    "   ^\n" +
                  dir + "/parts/outer.xml:2:3: note: included from here\n" + dir +
                  "/main.xml:2:3: note: included from here\n");
}

TEST(Include, MissingFileIsAnErrorAtTheSource) {
    const auto folder = test::scratchFolder("include-missing");
    const std::string main = test::writeText(folder / "main.xml", "<ui>\n  <include src=\"nowhere.xml\"/>\n</ui>\n");
    const UiLoadResult result = Ui::loadFile(main);
    EXPECT_FALSE(result.ui);
    EXPECT_EQ(test::printed(result.diagnostics),
              main + ":2:17: error: cannot open included file 'nowhere.xml' (looked for '" + folder.string() +
                  "/nowhere.xml')\n"
                  "   <include src=\"nowhere.xml\"/>\n"
                  "                 ^\n");
}

// A file named relative to a file given by a relative path is looked for where it resolves to, and the message
// says where that is.
TEST(Include, WhatWasLookedForIsTheResolvedPath) {
    const UiLoadResult result =
        test::loadMarkup("<ui>\n  <include src=\"controls.xml\"/>\n  <image src=\"cover.png\"/>\n</ui>\n", "parts/dash.xml");
    const std::string resolved = (std::filesystem::current_path() / "parts").string();
    EXPECT_EQ(test::printed(result.diagnostics),
              "parts/dash.xml:2:17: error: cannot open included file 'controls.xml' (looked for '" + resolved +
                  "/controls.xml')\n"
                  "   <include src=\"controls.xml\"/>\n"
                  "                 ^\n"
                  "parts/dash.xml:3:15: warning: image 'cover.png' not found (looked for '" + resolved + "/cover.png')\n"
                  "   <image src=\"cover.png\"/>\n"
                  "               ^\n");
}

TEST(Include, CycleIsAnErrorNamingEveryFileInIt) {
    const auto folder = test::scratchFolder("include-cycle");
    test::writeText(folder / "a.xml", "<ui-fragment>\n  <include src=\"b.xml\"/>\n</ui-fragment>\n");
    test::writeText(folder / "b.xml", "<ui-fragment>\n  <include src=\"./a.xml\"/>\n</ui-fragment>\n");
    const std::string main = test::writeText(folder / "main.xml", "<ui>\n  <include src=\"a.xml\"/>\n</ui>\n");
    const UiLoadResult result = Ui::loadFile(main);
    EXPECT_FALSE(result.ui);
    const std::string dir = folder.string();
    EXPECT_EQ(test::printed(result.diagnostics),
              dir + "/b.xml:2:17: error: include cycle: " + dir + "/a.xml -> " + dir + "/b.xml -> " + dir +
                  "/a.xml\n"
                  "   <include src=\"./a.xml\"/>\n"
                  "                 ^\n" +
                  dir + "/a.xml:2:3: note: included from here\n" + dir + "/main.xml:2:3: note: included from here\n");
}

TEST(Include, FileIncludingItselfIsACycle) {
    const auto folder = test::scratchFolder("include-self");
    const std::string main = test::writeText(folder / "main.xml", "<ui>\n  <include src=\"main.xml\"/>\n</ui>\n");
    const UiLoadResult result = Ui::loadFile(main);
    EXPECT_EQ(test::printed(result.diagnostics), main + ":2:17: error: include cycle: " + main + " -> " + main +
                                                     "\n   <include src=\"main.xml\"/>\n                 ^\n");
}

TEST(Include, IncludedRootMustBeAFragment) {
    const auto folder = test::scratchFolder("include-root");
    test::writeText(folder / "part.xml", "<ui>\n  <button/>\n</ui>\n");
    const std::string main = test::writeText(folder / "main.xml", "<ui>\n  <include src=\"part.xml\"/>\n</ui>\n");
    const UiLoadResult result = Ui::loadFile(main);
    EXPECT_EQ(test::printed(result.diagnostics),
              folder.string() + "/part.xml:1:1: error: the root element of an included file must be <ui-fragment>, "
                                "not <ui>\n <ui>\n ^\n" +
                  main + ":2:3: note: included from here\n");
}

// `glint lint` of a fragment: what a fragment included in <materials> or <data> holds is checked as there, and
// a reference to the including file's definitions is named in the closing note, not reported.
TEST(Include, FragmentCheckedAloneReadsDefinitionsAsTheirGroupWould) {
    const std::string fragment = "<ui-fragment>\n"
                                 "  <material name=\"brass\" extends=\"bronze\" roughness=\"2\"/>\n"
                                 "  <value name=\"a.b\" type=\"number\" default=\"x\"/>\n"
                                 "</ui-fragment>\n";
    std::vector<Diagnostic> alone;
    EXPECT_FALSE(markup::compileUi("part.xml", fragment, markup::readFileFromDisk, {}, alone,
                                   markup::Fragments::CheckAlone));
    EXPECT_EQ(test::printed(alone),
              "part.xml:2:54: error: invalid value '2' for 'roughness': expected a number from 0 to 1\n"
              "   <material name=\"brass\" extends=\"bronze\" roughness=\"2\"/>\n"
              "                                                      ^\n"
              "part.xml:3:44: error: invalid value 'x' for 'default': expected a number\n"
              "   <value name=\"a.b\" type=\"number\" default=\"x\"/>\n"
              "                                            ^\n"
              "part.xml:1:1: note: checked alone; left to the file that includes it: material 'bronze'\n"
              " <ui-fragment>\n"
              " ^\n");

    // Loaded as a UI, a fragment is refused.
    std::vector<Diagnostic> loaded;
    EXPECT_FALSE(markup::compileUi("part.xml", fragment, markup::readFileFromDisk, {}, loaded));
    ASSERT_EQ(loaded.size(), 1u);
    EXPECT_EQ(loaded[0].message, "the root element must be <ui>, not <ui-fragment> (a fragment is loaded through the "
                                 "<ui> that includes it; glint lint checks it alone)");
}

TEST(Include, SyntaxErrorInAnIncludedFileIsReportedThereAndTheIncluderStillChecked) {
    const auto folder = test::scratchFolder("include-syntax");
    test::writeText(folder / "part.xml", "<ui-fragment>\n  <row>\n</ui-fragment>\n");
    const std::string main = test::writeText(folder / "main.xml", "<ui>\n  <include src=\"part.xml\"/>\n  <buton/>\n</ui>\n");
    const UiLoadResult result = Ui::loadFile(main);
    ASSERT_EQ(result.diagnostics.size(), 3u) << test::printed(result.diagnostics);
    EXPECT_EQ(result.diagnostics[0].file, folder.string() + "/part.xml");
    EXPECT_EQ(result.diagnostics[0].message, "closing tag </ui-fragment> does not match <row>");
    EXPECT_EQ(result.diagnostics[1].message, "<row> is opened here");
    EXPECT_EQ(result.diagnostics[2].message, "unknown element <buton>; did you mean <button>?");
}

}  // namespace
}  // namespace glint
