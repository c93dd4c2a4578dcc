// Wrapped, clamped and aligned text. Each case computes the lines it expects by its own means: words split at the
// spaces by hand and put greedily on lines by the width HarfBuzz gives each candidate line shaped alone, so that
// the line breaking (ICU's UAX #14 iterator and setParagraph's fitting) is checked against a plain computation,
// not against itself. Layout's wrapped labels are checked against the lines' count times their advance.
#include "text/font_library.h"
#include "text/paragraph.h"
#include "text/text_boundaries.h"
#include "widgets/draw_list.h"
#include "widgets/layout.h"
#include "widgets/ui_tree.h"
#include "widgets/widget_defaults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace glint {
namespace {

constexpr int kSize = 20;
const std::string kEllipsis = "\u2026";
const std::string kShalom = "\xD7\xA9\xD7\x9C\xD7\x95\xD7\x9D";        // שלום
const std::string kOlam = "\xD7\xA2\xD7\x95\xD7\x9C\xD7\x9D";          // עולם
const std::string kSalam = "\xD8\xB3\xD9\x84\xD8\xA7\xD9\x85";         // سلام

// The lines a greedy breaker puts `words` (separated by single spaces) on at `width`: each line as many words as
// fit shaped together, at least one.
std::vector<std::string> greedyLines(FontLibrary& fonts, const std::vector<std::string>& words, float width,
                                     FontWeight weight = FontWeight::Bold) {
    std::vector<std::string> lines;
    std::string line;
    for (const std::string& word : words) {
        const std::string longer = line.empty() ? word : line + " " + word;
        if (!line.empty() && fonts.shape(longer, kSize, weight).width > width) {
            lines.push_back(line);
            line = word;
        } else {
            line = longer;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

std::vector<std::string> wordsOf(const std::string& text) {
    std::vector<std::string> words;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t space = std::min(text.find(' ', at), text.size());
        words.push_back(text.substr(at, space - at));
        at = space + 1;
    }
    return words;
}

std::vector<std::string> linesOf(const Paragraph& paragraph, const std::string& text) {
    std::vector<std::string> lines;
    for (const ParagraphLine& line : paragraph.lines) lines.push_back(text.substr(line.begin, line.end - line.begin));
    return lines;
}

const std::string kPangram = "The quick brown fox jumps over the lazy dog while five boxing wizards jump quickly";

TEST(Paragraph, BreaksAtWordsOnTheLongestLineThatFits) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    for (const float width : {90.0f, 160.0f, 237.0f, 400.0f}) {
        for (const FontWeight weight : {FontWeight::Normal, FontWeight::Bold}) {
            const Paragraph set = setParagraph(*fonts, kPangram, width, {kSize, weight, 0});
            const std::vector<std::string> expected = greedyLines(*fonts, wordsOf(kPangram), width, weight);
            EXPECT_EQ(linesOf(set, kPangram), expected) << "width " << width;
            for (const ParagraphLine& line : set.lines) EXPECT_LE(line.shaped.width, width);
            std::printf("width %.0f, %s: %zu lines\n", width, weight == FontWeight::Bold ? "bold" : "normal",
                        set.lines.size());
        }
    }
}

TEST(Paragraph, ANewlineEndsALineAndAWordWiderThanTheLineBreaksBetweenItsLetters) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const std::string text = "one\ntwo three";
    EXPECT_EQ(linesOf(setParagraph(*fonts, text, 1000.0f, {kSize, FontWeight::Bold, 0}), text),
              (std::vector<std::string>{"one", "two three"}));
    // Each line of the long word holds as many letters as fit: one more would not.
    const std::string word = "Donaudampfschifffahrtsgesellschaft";
    const float width = 120.0f;
    const Paragraph set = setParagraph(*fonts, word, width, {kSize, FontWeight::Bold, 0});
    const std::vector<std::string> lines = linesOf(set, word);
    ASSERT_GT(lines.size(), 2u);
    std::string joined;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        joined += lines[i];
        EXPECT_LE(fonts->shape(lines[i], kSize, FontWeight::Bold).width, width);
        if (i + 1 < lines.size()) {
            EXPECT_GT(fonts->shape(lines[i] + lines[i + 1].substr(0, 1), kSize, FontWeight::Bold).width, width);
        }
    }
    EXPECT_EQ(joined, word);
}

TEST(Paragraph, MaxLinesEndsTheLastLineInAnEllipsisThatFits) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const float width = 160.0f;
    const std::vector<std::string> all = greedyLines(*fonts, wordsOf(kPangram), width);
    ASSERT_GT(all.size(), 3u);
    const Paragraph set = setParagraph(*fonts, kPangram, width, {kSize, FontWeight::Bold, 2});
    ASSERT_EQ(set.lines.size(), 2u);
    EXPECT_EQ(kPangram.substr(set.lines[0].begin, set.lines[0].end - set.lines[0].begin), all[0]);
    // The second line is its own words with the ellipsis after them, cut a letter at a time until that fits.
    std::string cut = all[1];
    while (fonts->shape(cut + kEllipsis, kSize, FontWeight::Bold).width > width) {
        cut.pop_back();
        while (!cut.empty() && cut.back() == ' ') cut.pop_back();
    }
    const ShapedText expected = fonts->shape(cut + kEllipsis, kSize, FontWeight::Bold);
    ASSERT_EQ(set.lines[1].shaped.glyphs.size(), expected.glyphs.size());
    for (std::size_t i = 0; i < expected.glyphs.size(); ++i) {
        EXPECT_EQ(set.lines[1].shaped.glyphs[i].glyphIndex, expected.glyphs[i].glyphIndex);
    }
    EXPECT_LE(set.lines[1].shaped.width, width);
    EXPECT_EQ(set.lines[1].shaped.glyphs.back().glyphIndex, fonts->shape(kEllipsis, kSize, FontWeight::Bold).glyphs[0].glyphIndex);
    // Text that fits its lines takes no ellipsis.
    const Paragraph fits = setParagraph(*fonts, "short text", width, {kSize, FontWeight::Bold, 2});
    ASSERT_EQ(fits.lines.size(), 1u);
    EXPECT_EQ(fits.lines[0].shaped.width, fonts->shape("short text", kSize, FontWeight::Bold).width);
}

// Hebrew and Arabic between Latin words: the lines break at the spaces as they would in Latin, and a paragraph
// whose first strong letter is Hebrew is right to left on every line, including a line that starts in Latin.
TEST(Paragraph, MixedScriptsBreakAtSpacesInTheParagraphsDirection) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const std::string text = kShalom + " " + kOlam + " Glint " + kSalam + " lights " + kShalom + " widgets";
    const float width = 110.0f;
    const Paragraph set = setParagraph(*fonts, text, width, {kSize, FontWeight::Bold, 0});
    EXPECT_TRUE(set.rightToLeft);
    std::vector<std::string> expected;
    std::string line;
    for (const std::string& word : wordsOf(text)) {
        const std::string longer = line.empty() ? word : line + " " + word;
        if (!line.empty() && fonts->shape(longer, kSize, FontWeight::Bold, true).width > width) {
            expected.push_back(line);
            line = word;
        } else {
            line = longer;
        }
    }
    expected.push_back(line);
    EXPECT_EQ(linesOf(set, text), expected);
    // In a right-to-left paragraph the line's first character is drawn rightmost, whatever its script.
    for (const ParagraphLine& l : set.lines) {
        ASSERT_FALSE(l.shaped.glyphs.empty());
        const auto rightmost = std::max_element(l.shaped.glyphs.begin(), l.shaped.glyphs.end(),
                                                [](const ShapedGlyph& a, const ShapedGlyph& b) { return a.x < b.x; });
        const std::string first = text.substr(l.begin, l.end - l.begin);
        const bool startsLatin = first[0] >= 'A' && first[0] <= 'z';
        // A Latin word's glyphs run left to right inside it: its first letter is at the word's left edge.
        if (startsLatin) {
            EXPECT_GT(rightmost->cluster, 0u) << first;  // clusters count from the line's first byte
        } else {
            EXPECT_EQ(rightmost->cluster, 0u) << first;
        }
    }
}

TEST(Paragraph, TheBoldFaceIsWiderAndOnlyItsOwnGlyphs) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const ShapedText normal = fonts->shape("Weighty", kSize, FontWeight::Normal);
    const ShapedText bold = fonts->shape("Weighty", kSize, FontWeight::Bold);
    std::printf("'Weighty' at %d px: normal %.2f px, bold %.2f px\n", kSize, normal.width, bold.width);
    EXPECT_LT(normal.width, bold.width);
    EXPECT_EQ(normal.weight, FontWeight::Normal);
    // The atlas keeps the faces apart: the same glyph index in each is a glyph of its own.
    const AtlasGlyph a = fonts->glyph(normal.glyphs[0].glyphIndex, kSize, FontWeight::Normal);
    const AtlasGlyph b = fonts->glyph(normal.glyphs[0].glyphIndex, kSize, FontWeight::Bold);
    EXPECT_FALSE(a.x == b.x && a.y == b.y);
}

std::unique_ptr<Widget> wrappingLabel(const std::string& text, Length width) {
    std::unique_ptr<Widget> label = makeWidget(WidgetKind::Label);
    label->text = text;
    label->fontSize = kSize;
    label->wrap = true;
    label->width = width;
    return label;
}

// A column 200 wide with a wrapping label of auto width: the label takes the column's width and is as tall as its
// lines, and the button below it starts there.
TEST(WrappedLabel, IsAsTallAsItsLinesAtTheWidthLayoutGivesIt) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    Widget column;
    column.kind = WidgetKind::Column;
    column.width = {Length::Unit::Pixels, 200.0f};
    column.spacing = 6.0f;
    column.children.push_back(wrappingLabel(kPangram, {}));
    column.children.back()->lineHeight = 1.25f;
    column.children.push_back(makeWidget(WidgetKind::Button));
    column.children.back()->width = {Length::Unit::Pixels, 80.0f};
    layout(column, {0, 0, 1000, 1000}, *bundledTextMeasurer());
    const std::size_t lines = greedyLines(*fonts, wordsOf(kPangram), 200.0f).size();
    const ShapedText metrics = fonts->shape("", kSize, FontWeight::Bold);
    const float expected = std::ceil(static_cast<float>(lines) * 1.25f * (metrics.ascent + metrics.descent));
    const Widget& label = *column.children[0];
    std::printf("%zu lines: label %.0f x %.0f\n", lines, label.frame.width, label.frame.height);
    EXPECT_LE(label.frame.width, 200.0f);
    EXPECT_GT(label.frame.width, 150.0f);
    EXPECT_FLOAT_EQ(label.frame.height, expected);
    EXPECT_FLOAT_EQ(column.children[1]->frame.y, expected + 6.0f);
    EXPECT_FLOAT_EQ(column.frame.height, expected + 6.0f + 48.0f);  // measured at its own width too
}

// In a row, a fill label's lines break at its share, and the row is as tall as they are where it is auto.
TEST(WrappedLabel, AFillShareInARowSetsItsLines) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    Widget row;
    row.kind = WidgetKind::Row;
    row.width = {Length::Unit::Pixels, 400.0f};
    row.children.push_back(makeWidget(WidgetKind::Button));
    row.children.back()->width = {Length::Unit::Pixels, 160.0f};
    row.children.push_back(wrappingLabel(kPangram, {Length::Unit::Fill, 0.0f}));
    layout(row, {0, 0, 1000, 1000}, *bundledTextMeasurer());
    const Widget& label = *row.children[1];
    const ShapedText metrics = fonts->shape("", kSize, FontWeight::Bold);
    const std::size_t lines = greedyLines(*fonts, wordsOf(kPangram), 240.0f).size();
    EXPECT_FLOAT_EQ(label.frame.width, 240.0f);
    EXPECT_FLOAT_EQ(label.frame.height, std::ceil(static_cast<float>(lines) * (metrics.ascent + metrics.descent)));
}

// max-lines on a label that does not wrap: its one line takes the column's 120 pixels, not its whole advance, and is
// drawn cut with an ellipsis there; without max-lines the same label is as wide as its text and runs past.
TEST(WrappedLabel, MaxLinesWithoutWrapCutsTheOneLineAtTheWidthGivenWithAnEllipsis) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    UiTree tree;
    tree.root.kind = WidgetKind::Column;
    tree.root.width = {Length::Unit::Pixels, 120.0f};
    for (const float maxLines : {1.0f, 0.0f}) {
        std::unique_ptr<Widget> label = makeWidget(WidgetKind::Label);
        label->text = kPangram;
        label->fontSize = kSize;
        label->maxLines = maxLines;
        tree.root.children.push_back(std::move(label));
    }
    layout(tree.root, {0, 0, 1000, 1000}, *bundledTextMeasurer());
    const ShapedText whole = fonts->shape(kPangram, kSize, FontWeight::Bold);
    const Widget &cut = *tree.root.children[0], &uncut = *tree.root.children[1];
    std::printf("max-lines 1: %.0f x %.0f; none: %.0f x %.0f (the line's advance %.1f)\n", cut.frame.width,
                cut.frame.height, uncut.frame.width, uncut.frame.height, whole.width);
    EXPECT_FLOAT_EQ(cut.frame.width, 120.0f);
    EXPECT_FLOAT_EQ(cut.frame.height, std::ceil(whole.ascent + whole.descent));
    EXPECT_FLOAT_EQ(uncut.frame.width, std::ceil(whole.width));
    std::vector<DrawCommand> commands;
    collectDrawList(tree, commands);
    const TextRun& run = std::get<TextRun>(commands.front());
    EXPECT_EQ(run.box.width, 120.0f);
    const Paragraph drawn = setParagraph(*fonts, run.text, run.box.width, {kSize, run.weight, run.maxLines, run.lineHeight});
    ASSERT_EQ(drawn.lines.size(), 1u);
    EXPECT_LE(drawn.lines[0].shaped.width, 120.0f);
    const std::uint32_t ellipsis = fonts->shape(kEllipsis, kSize, FontWeight::Bold).glyphs.front().glyphIndex;
    EXPECT_EQ(drawn.lines[0].shaped.glyphs.back().glyphIndex, ellipsis);
}

// With no width from above (measured alone, as an auto-width container asks), a wrapping label takes its whole line
// as CSS's max-content does, and its max-width, where it has one, is the width its lines break at.
TEST(WrappedLabel, WithNoWidthFromAboveItTakesItsWholeLineWithinItsMaxWidth) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const ShapedText whole = fonts->shape(kPangram, kSize, FontWeight::Bold);
    const float lineHeight = whole.ascent + whole.descent;
    Widget column;
    column.kind = WidgetKind::Column;
    column.padding = 10.0f;
    column.children.push_back(wrappingLabel(kPangram, {}));
    const MeasuredSize unbounded = measure(column, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(unbounded.width, std::ceil(whole.width) + 20.0f);
    EXPECT_FLOAT_EQ(unbounded.height, std::ceil(lineHeight) + 20.0f);
    column.children.back()->maxWidth = 150.0f;
    const MeasuredSize capped = measure(column, *bundledTextMeasurer());
    const std::size_t lines = greedyLines(*fonts, wordsOf(kPangram), 150.0f).size();
    std::printf("no width from above: %.0f x %.0f; max-width 150: %.0f x %.0f, %zu lines\n", unbounded.width,
                unbounded.height, capped.width, capped.height, lines);
    EXPECT_GT(lines, 3u);
    EXPECT_FLOAT_EQ(capped.width, 150.0f + 20.0f);
    EXPECT_FLOAT_EQ(capped.height, std::ceil(static_cast<float>(lines) * lineHeight) + 20.0f);
    // Laid out, the column is as wide as that and the label breaks its lines there.
    layout(column, {0, 0, 1000, 1000}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(column.frame.width, 170.0f);
    EXPECT_FLOAT_EQ(column.children.back()->frame.height, capped.height - 20.0f);
}

// A paragraph takes one direction, its first strong character's, for all its lines: a Hebrew line, then after a
// newline a line that is all Latin, are both set right to left and both drawn from the right (CSS's dir="auto").
TEST(WrappedLabel, EveryLineTakesTheParagraphsDirection) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const std::string text = kShalom + " " + kOlam + "\nHello world";
    const Paragraph paragraph = setParagraph(*fonts, text, 400.0f, {kSize, FontWeight::Bold, 0, 1.0f});
    EXPECT_TRUE(paragraph.rightToLeft);
    EXPECT_EQ(linesOf(paragraph, text), (std::vector<std::string>{kShalom + " " + kOlam, "Hello world"}));
    UiTree tree;
    tree.root.children.push_back(wrappingLabel(text, {Length::Unit::Pixels, 400.0f}));
    std::vector<DrawCommand> commands;
    collectDrawList(tree, commands);
    ASSERT_EQ(commands.size(), 1u);
    EXPECT_EQ(std::get<TextRun>(commands.front()).alignment, Alignment::End) << "start is the right edge, for each line";
}

// text-align's start and end are the edges the text's direction begins and ends at; a button centres by default.
TEST(WrappedLabel, TextAlignFollowsTheParagraphsDirection) {
    UiTree tree;
    for (const std::string& text : {std::string("Latin"), kShalom + " Glint"}) {
        for (const Alignment align : {Alignment::Start, Alignment::Center, Alignment::End}) {
            std::unique_ptr<Widget> label = makeWidget(WidgetKind::Label);
            label->text = text;
            label->textAlignment = align;
            tree.root.children.push_back(std::move(label));
        }
    }
    tree.root.children.push_back(makeWidget(WidgetKind::Button));
    tree.root.children.back()->text = "OK";
    std::vector<DrawCommand> commands;
    collectDrawList(tree, commands);
    std::vector<Alignment> drawn;
    for (const DrawCommand& command : commands) {
        if (const TextRun* run = std::get_if<TextRun>(&command)) drawn.push_back(run->alignment);
    }
    EXPECT_EQ(drawn, (std::vector<Alignment>{Alignment::Start, Alignment::Center, Alignment::End, Alignment::End,
                                             Alignment::Center, Alignment::Start, Alignment::Center}));
}

}  // namespace
}  // namespace glint
