#include "markup/source_text.h"
#include "markup/src/xml_scanner.h"

#include <gtest/gtest.h>

namespace glint::markup {
namespace {

SourcePosition errorPosition(const std::string& text) {
    const ScanResult scan = scanXml(text);
    EXPECT_FALSE(scan.errors.empty()) << "no error found in: " << text;
    return scan.errors.empty() ? SourcePosition{} : SourceText("x.xml", text).positionOf(scan.errors.front().offset);
}

// Every error's column on a one-line text, in order.
std::vector<int> errorColumns(const std::string& text) {
    std::vector<int> columns;
    for (const SyntaxError& error : scanXml(text).errors) {
        columns.push_back(SourceText("x.xml", text).positionOf(error.offset).column);
    }
    return columns;
}

TEST(XmlScanner, RecordsTagAndAttributePositionsAcrossLines) {
    const std::string text = "<ui>\n  <!-- <button> in a comment -->\n  <button\n      id=\"a\" width='3'/>\n</ui>\n";
    const ScanResult scan = scanXml(text);
    ASSERT_TRUE(scan.errors.empty());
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

TEST(XmlScanner, AcceptsWellFormedReferencesCharactersAndComments) {
    EXPECT_TRUE(scanXml("<ui a=\"&amp;&lt;&gt;&quot;&apos;&#38;&#x1F600;\">x &amp; y<!-- a - b --></ui>").errors.empty());
    EXPECT_TRUE(scanXml("<ui a=\"caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\"/>").errors.empty());
    EXPECT_TRUE(scanXml("<ui>\t\r\n</ui>").errors.empty());
}

TEST(XmlScanner, FindsEveryInvalidUtf8Sequence) {
    EXPECT_EQ(errorColumns("<ui a=\"caf\xE9\"/>"), std::vector<int>{11});          // Latin-1, not UTF-8
    EXPECT_EQ(errorColumns("<ui a=\"\x80\"/>"), std::vector<int>{8});              // a lone continuation byte
    EXPECT_EQ(errorColumns("<ui a=\"\xC0\xAF\"/>"), (std::vector<int>{8, 9}));    // an overlong '/'
    EXPECT_EQ(errorColumns("<ui a=\"\xED\xA0\x80\"/>"), (std::vector<int>{8, 9, 10}));  // a surrogate
    EXPECT_EQ(errorColumns("<ui a=\"\xF4\x90\x80\x80\"/>").front(), 8);          // above U+10FFFF
    EXPECT_EQ(errorColumns("<ui>\xE2\x82</ui>"), (std::vector<int>{5, 6}));        // cut short
    EXPECT_EQ(errorColumns("<ui a=\"\x01\"/>"), std::vector<int>{8});              // a control character
    EXPECT_EQ(errorColumns("<ui a=\"\xEF\xBF\xBF\"/>"), std::vector<int>{8});    // U+FFFF
    // A whole file in another encoding: the first ten, then one error that says more follow.
    EXPECT_EQ(scanXml("<ui a=\"" + std::string(40, '\xE9') + "\"/>").errors.size(), 11u);
}

TEST(XmlScanner, FindsDoubleHyphensInComments) {
    EXPECT_EQ(errorColumns("<ui><!-- use --env here --></ui>"), std::vector<int>{14});
    EXPECT_EQ(errorColumns("<ui><!-- ends badly ---></ui>"), std::vector<int>{21});
    // Before the structure breaks: both the hyphens and the unclosed comment.
    EXPECT_EQ(errorColumns("<ui><!-- a -- b </ui>"), (std::vector<int>{5, 12}));
}

TEST(XmlScanner, FindsAmpersandsThatBeginNoReference) {
    EXPECT_EQ(errorColumns("<ui a=\"salt & pepper\"/>"), std::vector<int>{13});
    EXPECT_EQ(errorColumns("<ui a=\"&nbsp;\"/>"), std::vector<int>{8});
    EXPECT_EQ(errorColumns("<ui a=\"&amp\"/>"), std::vector<int>{8});
    EXPECT_EQ(errorColumns("<ui a=\"&#;&#x;&#12a;\"/>"), (std::vector<int>{8, 11, 15}));
    EXPECT_EQ(errorColumns("<ui a=\"&#0;&#xD800;&#1114112;\"/>"), (std::vector<int>{8, 12, 20}));
    EXPECT_EQ(errorColumns("<ui>fish & chips</ui>"), std::vector<int>{10});
}

}  // namespace
}  // namespace glint::markup
