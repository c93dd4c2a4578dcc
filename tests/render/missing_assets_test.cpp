// Pictures and models a UI names but that cannot be read: the frame is still drawn, the rest of the UI with it,
// and each missing file is named once on stderr, not once per frame (a picture at the attribute that names it).
// A picture that is not there, or an <image> with none, is also a load warning at its place; a material's
// backplate is drawn without the picture. Maps a material names are checked earlier: a missing one is a load error
// at its attribute.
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
    EXPECT_EQ(occurrences(printed, "glint: missing_assets.xml:3:17: cannot read image 'no-such-cover.png'"), 1u) << printed;
    EXPECT_EQ(occurrences(printed, "glint: cannot read model 'no-such-knob.obj'"), 1u) << printed;

    const Rgba8Image frame = scene.renderer->readPixels();
    const test::RegionStats gold = test::regionStats(frame, 84, 4, 116, 36);
    EXPECT_GT(gold.meanRed, gold.meanBlue + 30.0) << "the gold button beside the missing files is not drawn";
}

TEST(MissingAssets, AnImageWithoutItsPictureDrawsTheBackplateItsMaterialAsksFor) {
    HeadlessScene scene = test::openHeadlessScene(R"(<ui width="120" height="40" bloom="0" legibility-guard="false">
  <row>
    <image material="gold" width="40" height="40"/>
    <image src="no-such-cover.png" material="gold" width="40" height="40"/>
    <image width="40" height="40"/>
  </row>
</ui>)", "backplates.xml", PixelSize{120, 40});
    ASSERT_TRUE(scene.ready());
    // Each missing picture is a warning at its place, and the UI runs.
    EXPECT_EQ(scene.diagnostics.size(), 3u);
    const std::pair<int, int> places[] = {{3, 5}, {4, 17}, {5, 5}};
    for (std::size_t i = 0; i < std::min<std::size_t>(scene.diagnostics.size(), 3); ++i) {
        EXPECT_EQ(scene.diagnostics[i].severity, Severity::Warning) << formatDiagnostic(scene.diagnostics[i]);
        EXPECT_EQ(std::pair(scene.diagnostics[i].line, scene.diagnostics[i].column), places[i])
            << formatDiagnostic(scene.diagnostics[i]);
    }

    testing::internal::CaptureStderr();
    const Result<bool> drawn = scene.renderer->render(*scene.ui, *scene.lighting);
    const std::string printed = testing::internal::GetCapturedStderr();
    ASSERT_TRUE(drawn) << drawn.error();
    // Only the picture that was named is looked for, and its message says where it was named.
    EXPECT_EQ(occurrences(printed, "glint: backplates.xml:4:17: cannot read image 'no-such-cover.png': no such file"), 1u)
        << printed;
    EXPECT_EQ(occurrences(printed, "cannot read image"), 1u) << printed;

    const Rgba8Image frame = scene.renderer->readPixels();
    const test::RegionStats withoutSrc = test::regionStats(frame, 8, 8, 32, 32);
    const test::RegionStats unreadable = test::regionStats(frame, 48, 8, 72, 32);
    const test::RegionStats bare = test::regionStats(frame, 88, 8, 112, 32);
    std::printf("mean red, blue: no src %.1f, %.1f; unreadable src %.1f, %.1f; no material %.1f, %.1f\n",
                withoutSrc.meanRed, withoutSrc.meanBlue, unreadable.meanRed, unreadable.meanBlue, bare.meanRed,
                bare.meanBlue);
    EXPECT_GT(withoutSrc.meanRed, withoutSrc.meanBlue + 30.0) << "no gold backplate behind the image without a src";
    EXPECT_GT(unreadable.meanRed, unreadable.meanBlue + 30.0) << "no gold backplate behind the unreadable picture";
    EXPECT_GT(withoutSrc.meanRed, bare.meanRed + 30.0) << "the backplate is no brighter than the empty background";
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
