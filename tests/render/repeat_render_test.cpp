// A <repeat>'s rows redrawn by renderIfChanged after list edits give, to the bit, the frame render() draws whole:
// a changed field redraws only that row's part of the frame.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "snapshot/snapshot.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace glint {
namespace {

// Each change, made to two scenes of `file`: one redrawn by renderIfChanged, one drawn whole by render(); their
// pixels must agree to the bit. `bounded`: the changes that must redraw under 15% of the frame.
void expectPartsGiveTheWholeFrame(const char* file,
                                  const std::vector<std::pair<std::string, std::function<void(Ui&)>>>& changes,
                                  const std::function<bool(const std::string&)>& bounded) {
    SnapshotRequest request;
    request.uiPath = test::sourcePath(file);
    HeadlessScene partialScene = openHeadlessScene(request);
    HeadlessScene wholeScene = openHeadlessScene(request);
    ASSERT_TRUE(partialScene.ready() && wholeScene.ready()) << partialScene.error;
    ASSERT_TRUE(partialScene.renderer->renderIfChanged(*partialScene.ui, *partialScene.lighting));
    for (const auto& [name, change] : changes) {
        change(*partialScene.ui);
        change(*wholeScene.ui);
        partialScene.ui->update(1.0);
        wholeScene.ui->update(1.0);
        const Result<bool> drawn = partialScene.renderer->renderIfChanged(*partialScene.ui, *partialScene.lighting);
        ASSERT_TRUE(drawn && drawn.value()) << name;
        const float share = partialScene.renderer->lastRedrawnShare();
        ASSERT_TRUE(wholeScene.renderer->render(*wholeScene.ui, *wholeScene.lighting));
        const Rgba8Image a = partialScene.renderer->readPixels();
        const Rgba8Image b = wholeScene.renderer->readPixels();
        ASSERT_EQ(a.width(), b.width());
        ASSERT_EQ(a.height(), b.height());
        int worst = 0;
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                const Rgba8 p = a.at(x, y), q = b.at(x, y);
                worst = std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            }
        }
        std::printf("%-18s redrawn over %5.1f%% of the frame; largest difference from the whole frame %d/255\n",
                    name.c_str(), 100.0f * share, worst);
        EXPECT_EQ(worst, 0) << name;
        if (bounded(name)) {
            EXPECT_LT(share, 0.15f) << name;
        }
    }
}

TEST(RepeatRender, EditsOfTheListRedrawnInPartGiveTheWholeFrame) {
    // A field of one row redraws that row: 3.6% and 4.9% of the frame when measured, bounded at 3 times that.
    expectPartsGiveTheWholeFrame(
        "tests/render/repeat_rows.xml",
        {
            {"row 2 lit", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().set(2, "lit", true)); }},
            {"row 0 renamed", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().set(0, "title", std::string("Milestones"))); }},
            {"row inserted at 1", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().insert(1, {{"title", "Flamenco"}})); }},
            {"row 3 removed", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().remove(3)); }},
        },
        [](const std::string& name) { return name.starts_with("row 2") || name.starts_with("row 0"); });
}

// A <list-view>'s rows, recycled as it scrolls and rebound by edits and selection, give the whole frame to the bit.
TEST(ListViewRender, ScrolledEditedAndSelectedRowsRedrawnInPartGiveTheWholeFrame) {
    expectPartsGiveTheWholeFrame(
        "tests/render/list_view_rows.xml",
        {
            {"row 2 lit", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().set(2, "lit", true)); }},
            {"scrolled 100 px", [](Ui& ui) { ASSERT_TRUE(ui.scroll("tracks", 0.0f, -100.0f)); }},
            {"row inserted at 3", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().insert(3, {{"title", "Flamenco"}})); }},
            {"row 4 selected", [](Ui& ui) { ASSERT_TRUE(ui.setData("selected", 4.0)); }},
            {"row 5 removed", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().remove(5)); }},
            {"scrolled back", [](Ui& ui) { ASSERT_TRUE(ui.scroll("tracks", 0.0f, 400.0f)); }},
        },
        [](const std::string& name) { return name == "row 2 lit"; });
}


}  // namespace
}  // namespace glint
