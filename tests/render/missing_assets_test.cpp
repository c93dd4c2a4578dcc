// Pictures and models a UI names but that cannot be read: the frame is still drawn, the rest of the UI with it,
// and each missing file is named once on stderr, not once per frame. Maps a material names are checked earlier:
// a missing one is a load error at its attribute.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "pixel_stats.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

constexpr const char* kMissingImageAndModel = R"(<ui width="120" height="40" bloom="0" legibility-guard="false">
  <row>
    <image src="no-such-cover.png" width="40" height="40"/>
    <model src="no-such-knob.obj" width="40" height="40"/>
    <button material="gold" width="40" height="40" corner-radius="0" bevel="flat"/>
  </row>
</ui>)";

std::size_t occurrences(const std::string& text, const std::string& word) {
    std::size_t count = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++count;
    return count;
}

TEST(MissingAssets, UnreadableImageAndModelAreNamedOnceAndTheRestIsDrawn) {
    // A missing picture or model is found when drawing, not when loading.
    HeadlessScene scene = test::openHeadlessScene(kMissingImageAndModel, "missing_assets.xml", PixelSize{120, 40});
    ASSERT_TRUE(scene.ready());

    testing::internal::CaptureStderr();
    const Result<bool> first = scene.renderer->render(*scene.ui, *scene.lighting);
    const Result<bool> second = scene.renderer->render(*scene.ui, *scene.lighting);
    const std::string printed = testing::internal::GetCapturedStderr();
    ASSERT_TRUE(first) << first.error();
    ASSERT_TRUE(second) << second.error();
    EXPECT_EQ(occurrences(printed, "glint: cannot read image 'no-such-cover.png'"), 1u) << printed;
    EXPECT_EQ(occurrences(printed, "glint: cannot read model 'no-such-knob.obj'"), 1u) << printed;

    const Rgba8Image frame = scene.renderer->readPixels();
    const test::RegionStats gold = test::regionStats(frame, 84, 4, 116, 36);
    EXPECT_GT(gold.meanRed, gold.meanBlue + 30.0) << "the gold button beside the missing files is not drawn";
}

TEST(MissingAssets, MissingMaterialMapIsALoadErrorAtItsAttribute) {
    const UiLoadResult loaded = Ui::loadString(R"(<ui>
  <materials><material name="tile" extends="ceramic" bump-map="no-such-height.png"/></materials>
  <button material="tile"/>
</ui>)", "missing_map.xml");
    EXPECT_FALSE(loaded.ui);
    ASSERT_EQ(loaded.diagnostics.size(), 1u);
    EXPECT_EQ(loaded.diagnostics[0].line, 2);
    EXPECT_NE(loaded.diagnostics[0].message.find("image 'no-such-height.png' not found"), std::string::npos)
        << formatDiagnostic(loaded.diagnostics[0]);
}

}  // namespace
}  // namespace glint
