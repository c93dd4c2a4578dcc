// The element schema (runtime/interface/markup/src/schema.h) against what the compiler does: each default the table states is the one
// the compiler keeps when the attribute is left out, and the <lighting> ranges are Lighting::Builder's.
#include "markup_test_support.h"

#include "markup/src/schema.h"
#include "markup/ui_compiler.h"

#include <gtest/gtest.h>

namespace glint::test {
namespace {

using markup::AttributeSchema;
using markup::findElement;

std::unique_ptr<UiTree> compile(const std::string& text) {
    std::vector<Diagnostic> diagnostics;
    std::unique_ptr<UiTree> tree = markup::compileUi(
        "case.xml", text, [](const std::string&) { return std::nullopt; }, {}, diagnostics);
    EXPECT_TRUE(diagnostics.empty()) << printed(diagnostics);
    return tree;
}

// Every attribute of `element` that has a default in the table, written with that default.
std::string defaultsOf(std::string_view element) {
    std::string attributes;
    for (const AttributeSchema& attribute : findElement(element)->attributes) {
        if (attribute.fallback.empty()) continue;
        attributes += " " + std::string(attribute.name) + "=\"" + std::string(attribute.fallback) + "\"";
    }
    return attributes;
}

TEST(Schema, EveryDefaultTheTableStatesIsWhatTheCompilerKeepsWithoutTheAttribute) {
    const std::unique_ptr<UiTree> bare = compile(R"(<ui><lighting/><materials><material name="m"/></materials></ui>)");
    const std::string written = "<ui" + defaultsOf("ui") + "><lighting" + defaultsOf("lighting") +
                                "/><materials><material name=\"m\"" + defaultsOf("material") + "/></materials></ui>";
    std::printf("%s\n", written.c_str());
    const std::unique_ptr<UiTree> spelt = compile(written);
    ASSERT_TRUE(bare && spelt);
    EXPECT_EQ(spelt->declaredSize.width, bare->declaredSize.width);
    EXPECT_EQ(spelt->declaredSize.height, bare->declaredSize.height);
    EXPECT_EQ(spelt->background, bare->background);
    EXPECT_EQ(spelt->display, bare->display);
    EXPECT_EQ(spelt->viewerDistance, bare->viewerDistance);
    EXPECT_EQ(spelt->lighting, bare->lighting);
    EXPECT_EQ(spelt->behaviour.materials.defined.at("m"), bare->behaviour.materials.defined.at("m"));
}

TEST(Schema, LightingTakesTheRangesLightingBuilderChecks) {
    const IntRange widths = LightingDeclaration::kReflectionWidths;
    const IntRange levels = LightingDeclaration::kSpecularLevels;
    const std::unique_ptr<UiTree> widest =
        compile("<ui><lighting reflection-size=\"" + std::to_string(widths.maximum) + "\" specular-levels=\"" +
                std::to_string(levels.minimum) + "\"/></ui>");
    ASSERT_TRUE(widest);
    EXPECT_EQ(widest->lighting.reflectionWidth, widths.maximum);
    EXPECT_EQ(widest->lighting.specularLevels, levels.minimum);

    const UiLoadResult outside =
        loadMarkup("<ui><lighting reflection-size=\"" + std::to_string(widths.maximum + 1) + "\" specular-levels=\"" +
                   std::to_string(levels.minimum - 1) + "\"/></ui>");
    const std::string errors = printed(outside.diagnostics);
    EXPECT_NE(errors.find("expected a number from " + std::to_string(widths.minimum) + " to " +
                          std::to_string(widths.maximum)),
              std::string::npos);
    EXPECT_NE(errors.find("expected a number from " + std::to_string(levels.minimum) + " to " +
                          std::to_string(levels.maximum)),
              std::string::npos);
}

}  // namespace
}  // namespace glint::test
