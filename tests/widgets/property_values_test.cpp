#include "widgets/property_values.h"

#include <gtest/gtest.h>

#include <array>

namespace glint {
namespace {

TEST(PropertyValues, ColorsParseEveryHexFormAndNames) {
    EXPECT_EQ(parseColor("#fff"), glm::vec4(1.0f));
    EXPECT_EQ(parseColor("#ff0000"), glm::vec4(1, 0, 0, 1));
    const auto translucent = parseColor("#00ff0080");
    ASSERT_TRUE(translucent);
    EXPECT_NEAR(translucent->a, 128.0f / 255.0f, 1e-6f);
    EXPECT_EQ(parseColor("navy"), glm::vec4(0, 0, 128.0f / 255.0f, 1));
}

TEST(PropertyValues, ColorsRejectAnythingElse) {
    for (const char* bad : {"", "#", "#ff", "#fffff", "#ggg", "ff0000", "#ff0000 ", "Red", "#ff00000"}) {
        EXPECT_FALSE(parseColor(bad)) << "accepted '" << bad << "'";
    }
}

TEST(PropertyValues, LengthsTakePixelsPercentAndFill) {
    EXPECT_EQ(parseLength("120")->unit, Length::Unit::Pixels);
    EXPECT_EQ(parseLength("120px")->value, 120.0f);
    EXPECT_EQ(parseLength("50%")->unit, Length::Unit::Percent);
    EXPECT_EQ(parseLength("fill")->unit, Length::Unit::Fill);
    for (const char* bad : {"", "px", "-3", "12 px", "12em", "fill2", "1e999", "nan"}) {
        EXPECT_FALSE(parseLength(bad)) << "accepted '" << bad << "'";
    }
}

TEST(PropertyValues, NumbersMustBeWholeAndFinite) {
    EXPECT_EQ(parseNumber("0.25"), 0.25f);
    EXPECT_EQ(parseNumber("-2"), -2.0f);
    for (const char* bad : {"", " 1", "1 ", "+1", "1,5", "inf", "nan", "0x10"}) {
        EXPECT_FALSE(parseNumber(bad)) << "accepted '" << bad << "'";
    }
    EXPECT_EQ(parseInteger("640"), 640);
    EXPECT_FALSE(parseInteger("64.5"));
}

TEST(PropertyValues, DidYouMeanSuggestsOnlyCloseNames) {
    constexpr std::array<std::string_view, 3> names = {"button", "column", "spacer"};
    EXPECT_EQ(closestName("buton", names), "button");
    EXPECT_EQ(closestName("colum", names), "column");
    EXPECT_FALSE(closestName("slider", names));
    EXPECT_EQ(didYouMean("buton", names, "<", ">"), "; did you mean <button>?");
}

// A word that starts as a name does may be a short form of it, further off than a slip of the finger.
TEST(PropertyValues, DidYouMeanTakesAShortFormWithTheSameStart) {
    constexpr std::array<std::string_view, 3> ids = {"tracks", "play", "volume"};
    EXPECT_EQ(closestName("trax", ids), "tracks");  // 3 edits: too many for a 4-letter word without the start
    EXPECT_EQ(closestName("vol", ids), "volume");
    EXPECT_FALSE(closestName("trek", ids));         // 3 edits, and only "tr" in common
    EXPECT_FALSE(closestName("tra-ck-list", ids));  // the same start, but half the name is too far
}

}  // namespace
}  // namespace glint
