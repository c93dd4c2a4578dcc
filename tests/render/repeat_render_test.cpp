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

TEST(RepeatRender, EditsOfTheListRedrawnInPartGiveTheWholeFrame) {
    SnapshotRequest request;
    request.uiPath = test::sourcePath("tests/render/repeat_rows.xml");
    HeadlessScene partialScene = openHeadlessScene(request);
    HeadlessScene wholeScene = openHeadlessScene(request);
    ASSERT_TRUE(partialScene.ready() && wholeScene.ready()) << partialScene.error;
    ASSERT_TRUE(partialScene.renderer->renderIfChanged(*partialScene.ui, *partialScene.lighting));
    const std::vector<std::pair<std::string, std::function<void(Ui&)>>> changes = {
        {"row 2 lit", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().set(2, "lit", true)); }},
        {"row 0 renamed", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().set(0, "title", std::string("Milestones"))); }},
        {"row inserted at 1", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().insert(1, {{"title", "Flamenco"}})); }},
        {"row 3 removed", [](Ui& ui) { ASSERT_TRUE(ui.list("tracks").value().remove(3)); }},
    };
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
        // A field of one row redraws that row: 3.6% and 4.9% of the frame when measured, bounded at 3 times that.
        if (name.starts_with("row 2") || name.starts_with("row 0")) {
            EXPECT_LT(share, 0.15f) << name;
        }
    }
}

}  // namespace
}  // namespace glint
