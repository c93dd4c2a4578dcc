#include "markup/source_text.h"
#include "markup/xml_scanner.h"

#include <gtest/gtest.h>

namespace glint::markup {
namespace {

SourcePosition errorPosition(const std::string& text) {
    const ScanResult scan = scanXml(text);
    EXPECT_TRUE(scan.error) << "no error found in: " << text;
    return scan.error ? SourceText("x.xml", text).positionOf(scan.error->offset) : SourcePosition{};
}

TEST(XmlScanner, RecordsTagAndAttributePositionsAcrossLines) {
    const std::string text = "<ui>\n  <!-- <button> in a comment -->\n  <button\n      id=\"a\" width='3'/>\n</ui>\n";
    const ScanResult scan = scanXml(text);
    ASSERT_FALSE(scan.error);
    ASSERT_EQ(scan.startTags.size(), 2u);
    const SourceText source("x.xml", text);
    EXPECT_EQ(source.positionOf(scan.startTags[1].offset).line, 3);
    EXPECT_EQ(source.positionOf(scan.startTags[1].offset).column, 3);
    const ScannedAttribute* width = scan.startTags[1].attribute("width");
    ASSERT_NE(width, nullptr);
    EXPECT_EQ(source.positionOf(width->valueOffset).line, 4);
    EXPECT_EQ(source.positionOf(width->valueOffset).column, 21);
}

TEST(XmlScanner, FindsTheExactPlaceOfSyntaxErrors) {
    EXPECT_EQ(errorPosition("<ui>\n  <row>\n  </column>\n</ui>").line, 3);
    EXPECT_EQ(errorPosition("<ui>\n  <row>\n  </column>\n</ui>").column, 3);
    EXPECT_EQ(errorPosition("<ui>\n  <button id=a/>\n</ui>").column, 14);
    EXPECT_EQ(errorPosition("<ui>\n  <button id=\"a\"\n").line, 2);
    EXPECT_EQ(errorPosition("<ui>\n<row>\n</ui>").line, 3);
    EXPECT_EQ(errorPosition("<ui><!-- never closed </ui>").column, 5);
    EXPECT_EQ(errorPosition("<ui a=\"1\" a=\"2\"/>").column, 11);
    EXPECT_EQ(errorPosition("<ui/><ui/>").column, 6);
    EXPECT_EQ(errorPosition("").line, 1);
}

}  // namespace
}  // namespace glint::markup
