// The text attributes in markup (font-weight, text-align, wrap, max-lines, line-height) and text written between
// a widget's tags, with the exact message for each mistake.
#include "markup_test_support.h"

#include "widgets/draw_list.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

using test::loadClean;
using test::printed;

TEST(TextMarkup, TextAttributesReachTheWidgetAndStylesSetThem) {
    auto ui = loadClean(R"(<ui>
  <style selector=".caption" font-weight="normal" text-align="end"/>
  <column>
    <label class="caption" text="A"/>
    <label text="B" wrap="true" max-lines="3" line-height="1.4"/>
    <button text="OK"/>
    <button text="Left" text-align="start" font-weight="normal"/>
  </column>
</ui>)");
    ASSERT_TRUE(ui);
    const auto& w = UiInternals::tree(*ui).root.children.at(0)->children;
    EXPECT_EQ(w[0]->fontWeight, FontWeight::Normal);
    EXPECT_EQ(w[0]->textAlignment, Alignment::End);
    EXPECT_EQ(w[1]->fontWeight, FontWeight::Bold);  // the default
    EXPECT_TRUE(w[1]->wrap);
    EXPECT_FLOAT_EQ(w[1]->maxLines, 3.0f);
    EXPECT_FLOAT_EQ(w[1]->lineHeight, 1.4f);
    EXPECT_EQ(w[2]->textAlignment, Alignment::Center);  // a button's default
    EXPECT_EQ(w[3]->textAlignment, Alignment::Start);
    EXPECT_EQ(w[3]->fontWeight, FontWeight::Normal);
}

TEST(TextMarkup, AStateAndSetPropertyTakeTheWeight) {
    auto ui = loadClean(R"(<ui>
  <button id="b" text="Hover me" font-weight="normal">
    <state name="hovered" font-weight="bold"/>
  </button>
</ui>)");
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->setProperty("b", "font-weight", "bold"));
    EXPECT_EQ(UiInternals::tree(*ui).root.children.at(0)->fontWeight, FontWeight::Bold);
}

TEST(TextMarkup, TextBetweenTheTagsIsTheTextWithItsSpacesCollapsed) {
    auto ui = loadClean(R"(<ui>
  <column>
    <label>Hello</label>
    <button>  OK  </button>
    <label wrap="true">
      A caption written
      over two lines &amp; more
    </label>
    <label>{'Count: ' + format(3, "1")}</label>
  </column>
</ui>)");
    ASSERT_TRUE(ui);
    const auto& w = UiInternals::tree(*ui).root.children.at(0)->children;
    EXPECT_EQ(w[0]->text, "Hello");
    EXPECT_EQ(w[1]->text, "OK");
    EXPECT_EQ(w[2]->text, "A caption written over two lines & more");
    EXPECT_EQ(w[3]->text, "Count: 3");  // a binding, as in the attribute
}

TEST(TextMarkup, TextBetweenTheTagsIsAnErrorBesideTheAttributeOrWhereNoTextProperty) {
    const UiLoadResult result = Ui::loadString(R"(<ui>
  <column>
    <label text="Hi">Hello</label>
    <row>  stray words</row>
    <slider>50</slider>
  </column>
</ui>)", "case.xml");
    EXPECT_EQ(printed(result.diagnostics),
              "case.xml:3:22: error: <label> has both a text attribute and text between its tags: keep one\n"
              "     <label text=\"Hi\">Hello</label>\n"
              "                      ^\n"
              "case.xml:4:12: error: text is not allowed between the tags of <row>: only an element with a text "
              "property (<label>, <button>, <text-field>) takes it\n"
              "     <row>  stray words</row>\n"
              "            ^\n"
              "case.xml:5:13: error: text is not allowed between the tags of <slider>: only an element with a text "
              "property (<label>, <button>, <text-field>) takes it\n"
              "     <slider>50</slider>\n"
              "             ^\n");
}

TEST(TextMarkup, MistakesInTheTextAttributesAreNamedAtTheirColumn) {
    const UiLoadResult result = Ui::loadString(R"(<ui>
  <label text="A" font-weight="heavy" text-align="left" max-lines="-1" line-height="9"/>
  <column text-align="center"/>
  <label font-wieght="bold" text-align="strt"/>
</ui>)", "case.xml");
    const std::string out = printed(result.diagnostics);
    EXPECT_NE(out.find("case.xml:2:32: error: invalid value 'heavy' for 'font-weight': expected one of normal, bold"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:2:51: error: invalid value 'left' for 'text-align': expected one of start, center, end"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:2:68: error: invalid value '-1' for 'max-lines': expected a number from 0 to 1000"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:2:85: error: invalid value '9' for 'line-height': expected a number from 0.5 to 4"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:3:11: error: unknown attribute 'text-align' on <column>"), std::string::npos);
    EXPECT_NE(out.find("case.xml:4:10: error: unknown attribute 'font-wieght' on <label>; did you mean 'font-weight'?"),
              std::string::npos);
    EXPECT_NE(out.find("case.xml:4:41: error: invalid value 'strt' for 'text-align': expected one of start, center, "
                       "end; did you mean 'start'?"),
              std::string::npos);
}

// A container's background is one flat fill under its children, in its colour, its corner radius held to half
// the shorter side; a container without one draws nothing of its own.
TEST(TextMarkup, ABackgroundIsAFlatFillBeneathTheChildren) {
    auto ui = loadClean(R"(<ui>
  <column background="#ff000080" corner-radius="400" width="100" height="40"><label text="x"/></column>
  <row width="100" height="40"><label text="y"/></row>
</ui>)");
    ASSERT_TRUE(ui);
    UiTree& tree = UiInternals::tree(*ui);
    ui->layout({640, 360});
    std::vector<DrawCommand> commands;
    collectDrawList(tree, commands);
    ASSERT_EQ(commands.size(), 3u);
    const FlatFill* fill = std::get_if<FlatFill>(&commands[0]);
    ASSERT_TRUE(fill);
    EXPECT_EQ(fill->rect, tree.root.children[0]->frame);
    EXPECT_FLOAT_EQ(fill->cornerRadius, 20.0f);
    EXPECT_FLOAT_EQ(fill->color.r, 1.0f);
    EXPECT_NEAR(fill->color.a, 128.0f / 255.0f, 1e-6f);
    EXPECT_TRUE(std::holds_alternative<TextRun>(commands[1]));
    EXPECT_TRUE(std::holds_alternative<TextRun>(commands[2]));
}

}  // namespace
}  // namespace glint
