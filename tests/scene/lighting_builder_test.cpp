// Lighting::Builder refuses a reflection width or a number of specular levels outside the ranges a UI's <lighting>
// takes (LightingDeclaration::kReflectionWidths, kSpecularLevels), naming the value and the range, before it
// opens the source.
#include <glint/Lighting.h>
#include <glint/Ui.h>

#include <gtest/gtest.h>

#include <string>

namespace glint {
namespace {

std::string rangeText(IntRange range) { return std::to_string(range.minimum) + ".." + std::to_string(range.maximum); }

std::string errorOf(const Lighting::Builder& builder) {
    Result<std::unique_ptr<Lighting>> lighting = builder.build();
    EXPECT_FALSE(lighting);
    return lighting ? std::string() : lighting.error();
}

TEST(LightingBuilder, RefusesWhatTheMarkupRefusesWithTheSameRange) {
    const IntRange widths = LightingDeclaration::kReflectionWidths;
    const IntRange levels = LightingDeclaration::kSpecularLevels;
    EXPECT_EQ(errorOf(Lighting::Builder().reflectionWidth(widths.maximum + 1)),
              "reflection width " + std::to_string(widths.maximum + 1) + " is outside " + rangeText(widths));
    EXPECT_EQ(errorOf(Lighting::Builder().reflectionWidth(widths.minimum - 1)),
              "reflection width " + std::to_string(widths.minimum - 1) + " is outside " + rangeText(widths));
    EXPECT_EQ(errorOf(Lighting::Builder().specularLevels(levels.maximum + 1)),
              "specular levels " + std::to_string(levels.maximum + 1) + " is outside " + rangeText(levels));
    EXPECT_EQ(errorOf(Lighting::Builder().specularLevels(levels.minimum - 1)),
              "specular levels " + std::to_string(levels.minimum - 1) + " is outside " + rangeText(levels));
    EXPECT_EQ(rangeText(widths), "16..2048");
    EXPECT_EQ(rangeText(levels), "2..8");
}

}  // namespace
}  // namespace glint
