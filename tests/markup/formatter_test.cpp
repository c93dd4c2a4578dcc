// glint fmt: canonical markup that builds the same tree as its input, and formatting twice changes nothing.
#include "markup/markup_formatter.h"
#include "markup_test_support.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

std::string format(const std::string& text, const std::string& fileName = "case.xml") {
    std::vector<Diagnostic> diagnostics;
    const std::optional<std::string> formatted = markup::formatMarkupText(fileName, text, diagnostics);
    EXPECT_TRUE(formatted) << test::printed(diagnostics);
    return formatted.value_or("");
}

std::vector<std::string> roundTripInputs() {
    std::vector<std::string> paths;
    for (const char* sample : {"samples/first-button/first-button.xml", "samples/showcase/showcase.xml",
                               "samples/settings/settings.xml", "samples/settings/parts/setting-rows.xml"}) {
        paths.push_back(test::sourcePath(sample));
    }
    // The seeds that are well-formed XML (some are syntax errors on purpose).
    for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("tests/fuzz/corpus/markup"))) {
        std::vector<Diagnostic> ignored;
        if (markup::formatMarkupText("seed.xml", *test::readFile(entry.path().string()), ignored)) {
            paths.push_back(entry.path().string());
        }
    }
    return paths;
}

TEST(Formatter, PrintsCanonicalMarkup) {
    const std::string messy =
        "<ui   width='320'\n height=\"180\"><!-- keep me -->\n\n  <row><button id=\"a\" text=\"Tom &amp; Jerry &lt;3\""
        " tint='#fff'/>\n<spacer width=\"fill\"></spacer></row></ui>";
    EXPECT_EQ(format(messy), R"(<?xml version="1.0" encoding="UTF-8"?>
<ui width="320" height="180">
  <!-- keep me -->

  <row>
    <button id="a" text="Tom &amp; Jerry &lt;3" tint="#fff"/>
    <spacer width="fill"/>
  </row>
</ui>
)");
}

// A blank line the author left between elements groups them: one is kept, several read as one, and none is kept
// right after an opening tag.
TEST(Formatter, KeepsSingleBlankLinesBetweenElements) {
    const std::string grouped = "<ui>\n\n  <label id=\"title\"/>\n  <label id=\"subtitle\"/>\n\n\n\n"
                                "  <!-- controls -->\n  <row>\n    <button/>\n   \n    <button/>\n  </row>\n</ui>\n";
    const std::string expected = R"(<?xml version="1.0" encoding="UTF-8"?>
<ui>
  <label id="title"/>
  <label id="subtitle"/>

  <!-- controls -->
  <row>
    <button/>

    <button/>
  </row>
</ui>
)";
    EXPECT_EQ(format(grouped), expected);
    EXPECT_EQ(format(expected), expected);
}

TEST(Formatter, WrapsLongTagsWithTheAttributesAligned) {
    const std::string formatted = format(
        "<ui><button id=\"a-very-long-identifier\" material=\"brushed-metal\" width=\"120\" height=\"48\" "
        "corner-radius=\"24\" bevel=\"chamfer\" bevel-width=\"6\" curvature=\"0.25\" opacity=\"0.5\"/></ui>");
    EXPECT_EQ(formatted, R"(<?xml version="1.0" encoding="UTF-8"?>
<ui>
  <button id="a-very-long-identifier" material="brushed-metal" width="120" height="48" corner-radius="24"
          bevel="chamfer" bevel-width="6" curvature="0.25" opacity="0.5"/>
</ui>
)");
}

TEST(Formatter, FormattingIsIdempotentOnEverySampleAndSeed) {
    for (const std::string& path : roundTripInputs()) {
        const std::string once = format(*test::readFile(path), path);
        EXPECT_EQ(format(once, path), once) << path;
    }
}

TEST(Formatter, FormattedMarkupBuildsTheSameTree) {
    int compared = 0;
    for (const std::string& path : roundTripInputs()) {
        const std::string original = *test::readFile(path);
        const UiLoadResult before = Ui::loadString(original, path);
        const UiLoadResult after = Ui::loadString(format(original, path), path);
        EXPECT_EQ(before.diagnostics.size(), after.diagnostics.size()) << path;
        ASSERT_EQ(bool(before.ui), bool(after.ui)) << path;
        if (!before.ui) continue;
        EXPECT_EQ(test::dumpTree(UiInternals::tree(*after.ui)), test::dumpTree(UiInternals::tree(*before.ui))) << path;
        ++compared;
    }
    std::printf("trees compared: %d\n", compared);
    EXPECT_GE(compared, 4);  // the samples and the seeds that build a tree
}

TEST(Formatter, SyntaxErrorIsReportedAndNothingIsPrinted) {
    std::vector<Diagnostic> diagnostics;
    EXPECT_FALSE(markup::formatMarkupText("bad.xml", "<ui>\n  <row>\n</ui>\n", diagnostics));
    EXPECT_EQ(test::printed(diagnostics), "bad.xml:3:1: error: closing tag </ui> does not match <row>\n </ui>\n ^\n"
                                          "bad.xml:2:3: note: <row> is opened here\n   <row>\n   ^\n");
}

}  // namespace
}  // namespace glint
