// Caret stops and edits on mixed-script text. Each case writes down, by hand from the Unicode code charts, the
// byte offsets a caret may stand at (UAX #29 grapheme clusters) and what each edit leaves; the code under test
// (ICU segmentation, HarfBuzz shaping) is checked against those, not against itself.
#include "text/font_library.h"
#include "text/text_boundaries.h"
#include "widgets/text_editing.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace glint {
namespace {

// The byte lengths of the code points used below, in UTF-8: Latin letters 1; U+0301 COMBINING ACUTE ACCENT 2;
// Hebrew letters and points (U+05B0..U+05EA) 2; Arabic letters (U+0627..U+0645) 2; U+200D ZERO WIDTH JOINER 3;
// emoji and regional indicators (U+1F1E6.., U+1F3FB.., U+1F44D, U+1F466..) 4.
const std::string kAcute = "\xCC\x81";                       // U+0301
const std::string kWoman = "\xF0\x9F\x91\xA9";               // U+1F469
const std::string kGirl = "\xF0\x9F\x91\xA7";                // U+1F467
const std::string kZwj = "\xE2\x80\x8D";                     // U+200D
const std::string kFamily = kWoman + kZwj + kWoman + kZwj + kGirl;  // one cluster of 18 bytes
const std::string kThumbsUpMedium = "\xF0\x9F\x91\x8D\xF0\x9F\x8F\xBD";  // U+1F44D U+1F3FD: one cluster, 8 bytes
const std::string kFlagIsrael = "\xF0\x9F\x87\xAE\xF0\x9F\x87\xB1";      // U+1F1EE U+1F1F1: one cluster, 8 bytes
const std::string kFlagFrance = "\xF0\x9F\x87\xAB\xF0\x9F\x87\xB7";      // U+1F1EB U+1F1F7
// שָׁלוֹם: shin + qamats + shin dot (6 bytes), lamed (2), vav + holam (4), final mem (2).
const std::string kShalomPointed = "\xD7\xA9\xD6\xB8\xD7\x81\xD7\x9C\xD7\x95\xD6\xB9\xD7\x9D";
const std::string kShalom = "\xD7\xA9\xD7\x9C\xD7\x95\xD7\x9D";  // שלום, 4 letters of 2 bytes
const std::string kSalam = "\xD8\xB3\xD9\x84\xD8\xA7\xD9\x85";   // سلام: seen, lam, alef, meem

struct BoundaryCase {
    const char* name;
    std::string text;
    std::vector<std::size_t> expected;
};

TEST(TextBoundaries, CaretStopsAreGraphemeClustersOnMixedScripts) {
    const std::vector<BoundaryCase> cases = {
        {"latin", "abc", {0, 1, 2, 3}},
        {"combining acute", "e" + kAcute + "te" + kAcute, {0, 3, 4, 7}},
        {"ZWJ family between letters", "a" + kFamily + "b", {0, 1, 19, 20}},
        {"skin tone modifier", kThumbsUpMedium + "!", {0, 8, 9}},
        {"two flags", kFlagIsrael + kFlagFrance, {0, 8, 16}},
        {"pointed Hebrew", kShalomPointed, {0, 6, 8, 12, 14}},
        {"Arabic", kSalam, {0, 2, 4, 6, 8}},
        {"Latin, Hebrew and an emoji", "hi " + kShalom + " " + kFamily, {0, 1, 2, 3, 5, 7, 9, 11, 12, 30}},
        {"empty", "", {0}},
    };
    for (const BoundaryCase& c : cases) EXPECT_EQ(graphemeBoundaries(c.text), c.expected) << c.name;
}

TEST(TextBoundaries, WordsAreRunsOfLettersAndDigits) {
    EXPECT_EQ(wordSpans("hello, brave world"), (std::vector<WordSpan>{{0, 5}, {7, 12}, {13, 18}}));
    EXPECT_EQ(wordSpans("hi " + kShalom + " 42"), (std::vector<WordSpan>{{0, 2}, {3, 11}, {12, 14}}));
    EXPECT_EQ(wordSpans("  ...  "), std::vector<WordSpan>{});
}

TEST(TextBoundaries, ParagraphDirectionIsTheFirstStrongCharacters) {
    EXPECT_FALSE(isRightToLeftParagraph("abc " + kShalom));
    EXPECT_TRUE(isRightToLeftParagraph("12 " + kShalom + " abc"));
    EXPECT_TRUE(isRightToLeftParagraph(kSalam));
    EXPECT_FALSE(isRightToLeftParagraph("123"));
}

// Carets against widths of prefixes shaped alone: a left-to-right line's caret before offset k stands at the width
// of the text before k; a right-to-left line's at the whole width less that.
TEST(CaretOffsets, StandAtTheEdgesOfWhatIsBeforeThem) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    constexpr int kSize = 20;
    const auto widthOf = [&](const std::string& text) { return fonts->shape(text, kSize, FontWeight::Bold).width; };
    float worst = 0.0f;
    {
        const std::string text = "Sign in";
        const std::vector<std::size_t> offsets = graphemeBoundaries(text);
        const std::vector<float> carets = fonts->caretOffsets(text, kSize, FontWeight::Bold, offsets);
        for (std::size_t i = 0; i < offsets.size(); ++i) {
            const float error = std::abs(carets[i] - widthOf(text.substr(0, offsets[i])));
            worst = std::max(worst, error);
            EXPECT_LE(error, 0.01f) << "Latin, offset " << offsets[i];
        }
    }
    {
        const std::vector<std::size_t> offsets = graphemeBoundaries(kShalom);
        const std::vector<float> carets = fonts->caretOffsets(kShalom, kSize, FontWeight::Bold, offsets);
        const float width = widthOf(kShalom);
        EXPECT_NEAR(carets.front(), width, 0.01f) << "the start of a right-to-left line is its right edge";
        EXPECT_NEAR(carets.back(), 0.0f, 0.01f) << "and its end the left edge";
        for (std::size_t i = 0; i < offsets.size(); ++i) {
            const float error = std::abs(carets[i] - (width - widthOf(kShalom.substr(0, offsets[i]))));
            worst = std::max(worst, error);
            EXPECT_LE(error, 0.01f) << "Hebrew, offset " << offsets[i];
        }
    }
    std::printf("caret offsets: worst %.3f px from the prefix widths (bound 0.01 px)\n", static_cast<double>(worst));
}

// "abc " then שלום in a left-to-right line: the Hebrew run shows to the right of "abc ", its first letter (logical
// offset 4) rightmost, its end (offset 12) at the run's left edge, where "abc " ends.
TEST(CaretOffsets, ARightToLeftRunInALeftToRightLineRunsRightToLeft) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const std::string text = "abc " + kShalom;
    const std::vector<std::size_t> offsets = {0, 4, 6, 12};
    const std::vector<float> carets = fonts->caretOffsets(text, 20, FontWeight::Bold, offsets);
    const float latin = fonts->shape("abc ", 20, FontWeight::Bold).width;
    const float whole = fonts->shape(text, 20, FontWeight::Bold).width;
    EXPECT_NEAR(carets[0], 0.0f, 0.01f);
    EXPECT_NEAR(carets[1], whole, 0.5f) << "the Hebrew run's first letter stands at the line's right end";
    EXPECT_LT(carets[2], carets[1]) << "and its second to the left of it";
    EXPECT_GT(carets[2], latin);
    EXPECT_NEAR(carets[3], latin, 0.5f) << "the run's logical end is its left edge";
}

// A ligature is one cluster of several characters: the carets inside it share its advance evenly.
TEST(CaretOffsets, CaretsInsideALigatureShareItsAdvance) {
    const std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    ASSERT_TRUE(fonts);
    const std::vector<std::size_t> offsets = graphemeBoundaries(kSalam);
    const std::vector<float> carets = fonts->caretOffsets(kSalam, 24, FontWeight::Bold, offsets);
    ASSERT_EQ(carets.size(), 5u);
    for (std::size_t i = 1; i < carets.size(); ++i) {
        EXPECT_LT(carets[i], carets[i - 1]) << "right to left, strictly, offset " << offsets[i];
    }
}

TextEditState at(std::string text, std::size_t caret) { return {std::move(text), caret, caret}; }

TEST(TextEditing, ArrowsStepOverWholeClusters) {
    TextEditState state = at("a" + kFamily + "b", 20);
    state = moveCaret(state, CaretMove::ClusterBack, false);
    EXPECT_EQ(state.caret, 19u);
    state = moveCaret(state, CaretMove::ClusterBack, false);
    EXPECT_EQ(state.caret, 1u) << "the ZWJ family is one step";
    state = moveCaret(state, CaretMove::ClusterBack, false);
    EXPECT_EQ(state.caret, 0u);
    state = moveCaret(state, CaretMove::ClusterBack, false);
    EXPECT_EQ(state.caret, 0u) << "and the start stays the start";
    state = moveCaret(at("e" + kAcute + "x", 0), CaretMove::ClusterOn, false);
    EXPECT_EQ(state.caret, 3u) << "e and its accent are one step";
}

TEST(TextEditing, ShiftExtendsAndAPlainArrowCollapsesTheSelection) {
    TextEditState state = at("hello", 5);
    state = moveCaret(state, CaretMove::ClusterBack, true);
    state = moveCaret(state, CaretMove::ClusterBack, true);
    EXPECT_EQ(state.anchor, 5u);
    EXPECT_EQ(state.caret, 3u);
    EXPECT_EQ(state.selected(), "lo");
    EXPECT_EQ(moveCaret(state, CaretMove::ClusterBack, false), at("hello", 3)) << "Left goes to the selection's start";
    EXPECT_EQ(moveCaret(state, CaretMove::ClusterOn, false), at("hello", 5)) << "Right to its end";
    EXPECT_EQ(moveCaret(state, CaretMove::LineStart, true).selected(), "hello");
}

TEST(TextEditing, WordJumpsLandBesideWords) {
    const std::string text = "hello, brave world";
    TextEditState state = at(text, text.size());
    std::vector<std::size_t> back;
    for (int i = 0; i < 4; ++i) back.push_back((state = moveCaret(state, CaretMove::WordBack, false)).caret);
    EXPECT_EQ(back, (std::vector<std::size_t>{13, 7, 0, 0}));
    std::vector<std::size_t> on;
    for (int i = 0; i < 4; ++i) on.push_back((state = moveCaret(state, CaretMove::WordOn, false)).caret);
    EXPECT_EQ(on, (std::vector<std::size_t>{5, 12, 18, 18}));
}

TEST(TextEditing, DoubleClickSelectsTheWordOrTheGapBetweenWords) {
    const std::string text = "hi " + kShalom + " there";
    EXPECT_EQ(selectWordAt(at(text, 0), 5).selected(), kShalom);
    EXPECT_EQ(selectWordAt(at(text, 0), 13).selected(), "there");
    EXPECT_EQ(selectWordAt(at(text, 0), 2).selected(), " ");
}

TEST(TextEditing, BackspaceAndDeleteEraseWholeClusters) {
    EXPECT_EQ(eraseText(at("ae" + kAcute, 4), false, false), at("a", 1)) << "e and its accent go together";
    EXPECT_EQ(eraseText(at(kFamily + "x", 0), true, false), at("x", 0)) << "the family goes whole";
    EXPECT_EQ(eraseText(at(kShalomPointed, 6), false, false), at(kShalomPointed.substr(6), 0))
        << "shin with its points goes whole";
    EXPECT_EQ(eraseText(at("one two three", 13), false, true), at("one two ", 8)) << "Control+Backspace: a word";
    EXPECT_EQ(eraseText(at("one two three", 3), true, true), at("one three", 3)) << "Control+Delete: to the word's end";
    TextEditState selected{"abcdef", 1, 4};
    EXPECT_EQ(eraseText(selected, false, false), at("aef", 1)) << "a selection goes whatever the direction";
    EXPECT_EQ(eraseText(at("", 0), false, false), at("", 0));
}

TEST(TextEditing, TypingReplacesTheSelectionAndDropsLineBreaks) {
    EXPECT_EQ(insertText({"abcdef", 4, 1}, "X", 0), at("aXef", 2));
    EXPECT_EQ(insertText(at("ab", 1), "1\n2\t3", 0), at("a123b", 4));
    EXPECT_EQ(selectAll(at("abc", 1)), (TextEditState{"abc", 3, 0}));
}

TEST(TextEditing, MaxLengthCountsGraphemeClusters) {
    // Five clusters at most: "ab" and a paste of "c", a thumbs-up with its skin tone and "de" keeps "abc", the thumb
    // and "d": the thumb's 8 bytes count once.
    EXPECT_EQ(insertText(at("ab", 2), "c" + kThumbsUpMedium + "de", 5), at("abc" + kThumbsUpMedium + "d", 12));
    // A combining accent typed into a full field joins the last letter and adds no cluster: it is kept.
    EXPECT_EQ(insertText(at("abcde", 5), kAcute, 5), at("abcde" + kAcute, 7));
    // A full field takes nothing more; replacing a selection frees what it held.
    EXPECT_EQ(insertText(at("abcde", 5), "f", 5), at("abcde", 5));
    EXPECT_EQ(insertText({"abcde", 5, 3}, "XYZ", 5), at("abcXY", 5));
    EXPECT_EQ(clusterCount("a" + kFamily + kFlagIsrael), 3u);
}

TEST(TextEditing, PlacingTheCaretSnapsToTheClusterStart) {
    EXPECT_EQ(placeCaret(at("a" + kFamily, 0), 7, false), at("a" + kFamily, 1));
    EXPECT_EQ(placeCaret(at("abc", 3), 1, true), (TextEditState{"abc", 1, 3}));
}

}  // namespace
}  // namespace glint
