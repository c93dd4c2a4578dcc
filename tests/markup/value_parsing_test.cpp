// The value parsers markup adds to property_values: angles, durations, names; all strict.
#include "widgets/properties.h"
#include "widgets/property_values.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(ValueParsing, AnglesNeedDegOrRad) {
    EXPECT_NEAR(*parseAngle("90deg"), 1.5707963f, 1e-6f);
    EXPECT_NEAR(*parseAngle("-45deg"), -0.7853982f, 1e-6f);
    EXPECT_FLOAT_EQ(*parseAngle("1.5rad"), 1.5f);
    for (const char* bad : {"90", "deg", "90 deg", "90DEG", "90degs", "1.5rads", "+1rad", "nanrad", ""}) {
        EXPECT_FALSE(parseAngle(bad)) << "accepted '" << bad << "'";
    }
}

TEST(ValueParsing, DurationsNeedMsOrSAndAreNotNegative) {
    EXPECT_NEAR(*parseDuration("150ms"), 0.15, 1e-12);
    EXPECT_DOUBLE_EQ(*parseDuration("2s"), 2.0);
    EXPECT_DOUBLE_EQ(*parseDuration("0ms"), 0.0);
    for (const char* bad : {"150", "ms", "-1s", "1 s", "1sec", "1m", "1.5.5s", "infs", ""}) {
        EXPECT_FALSE(parseDuration(bad)) << "accepted '" << bad << "'";
    }
}

TEST(ValueParsing, NamesStartWithALetterOrUnderscore) {
    for (const char* good : {"play", "on_play", "player.volume", "a-b", "_x1"}) EXPECT_TRUE(isName(good)) << good;
    for (const char* bad : {"", "1play", "-x", "a b", "a{b}", ".a"}) EXPECT_FALSE(isName(bad)) << bad;
}

TEST(ValueParsing, ClassListsAreNormalisedToSingleSpaces) {
    const PropertyDescriptor& classes = *findProperty(WidgetKind::Button, "class");
    std::string error;
    EXPECT_EQ(std::get<std::string>(*parsePropertyValue(classes, "  primary \t large ", error)), "primary large");
    EXPECT_FALSE(parsePropertyValue(classes, "primary 2x", error));
    EXPECT_EQ(error, "expected names separated by spaces; '2x' is not a name");
}

TEST(ValueParsing, DidYouMeanCountsASwapOfNeighboursAsOneEdit) {
    constexpr std::string_view names[] = {"Card", "grid"};
    EXPECT_EQ(closestName("Crad", names), "Card");
}

}  // namespace
}  // namespace glint
