// Without GL: how the parts of a partial frame are merged (render/rect_merge.h) and when a frame is drawn again
// only in parts (render/frame_key.h).
#include "render/src/command_bounds.h"
#include "render/src/frame_key.h"
#include "render/src/rect_merge.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

using gl::WindowRect;

bool same(const WindowRect& a, const WindowRect& b) {
    return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}

TEST(RectMerge, WindowRectanglesMergeOnlyWhereTheyShareAPixel) {
    std::vector<WindowRect> apart = {{0, 0, 10, 10}, {10, 0, 10, 10}};  // side by side: no pixel in common
    EXPECT_FALSE(mergeNearRects(apart, 0));
    EXPECT_EQ(apart.size(), 2u);

    std::vector<WindowRect> overlapping = {{0, 0, 10, 10}, {9, 5, 10, 10}};
    EXPECT_TRUE(mergeNearRects(overlapping, 0));
    ASSERT_EQ(overlapping.size(), 1u);
    EXPECT_TRUE(same(overlapping[0], {0, 0, 19, 15}));
}

TEST(RectMerge, AMergedRectangleTakesInWhatItNowMeets) {
    // a and c are apart, b overlaps a only; the box around a and b overlaps c.
    std::vector<WindowRect> rects = {{0, 0, 10, 10}, {8, 20, 10, 10}, {5, 5, 10, 20}};
    EXPECT_TRUE(mergeNearRects(rects, 0));
    ASSERT_EQ(rects.size(), 1u);
    EXPECT_TRUE(same(rects[0], {0, 0, 18, 30}));
}

TEST(RectMerge, UiRectanglesWithinTheGapMerge) {
    std::vector<Rect> within = {{0.0f, 0.0f, 10.0f, 10.0f}, {10.5f, 0.0f, 10.0f, 10.0f}};
    EXPECT_TRUE(mergeNearRects(within, 1.0f));
    ASSERT_EQ(within.size(), 1u);
    EXPECT_EQ(within[0], (Rect{0.0f, 0.0f, 20.5f, 10.0f}));

    std::vector<Rect> beyond = {{0.0f, 0.0f, 10.0f, 10.0f}, {11.5f, 0.0f, 10.0f, 10.0f}};
    EXPECT_FALSE(mergeNearRects(beyond, 1.0f));
    EXPECT_EQ(beyond.size(), 2u);
}

LitSurface surface(Rect rect, glm::vec3 albedo = glm::vec3(0.5f)) {
    LitSurface s;
    s.rect = rect;
    s.material.albedo = albedo;
    return s;
}

FrameKey frame(std::vector<DrawCommand> commands) {
    FrameKey key;
    key.frame.commands = std::move(commands);
    key.frame.settings.size = {400, 300};
    return key;
}

std::vector<Rect> reachesOf(const FrameKey& key) {
    return redrawReaches(key.frame.commands, [](const TextRun& run) { return run.box; }, 1.0f);
}

std::optional<std::vector<WindowRect>> parts(const FrameKey& before, const FrameKey& now, bool overlayImage = false) {
    return partsToRedraw(before, reachesOf(before), now, reachesOf(now), overlayImage);
}

TEST(FrameParts, AChangedWidgetIsDrawnAgainWhereItIsInWindowPixels) {
    const FrameKey before = frame({surface({0, 0, 400, 300}), surface({10, 20, 30, 40})});
    const FrameKey now = frame({surface({0, 0, 400, 300}), surface({10, 20, 30, 40}, glm::vec3(0.9f))});
    const std::optional<std::vector<WindowRect>> drawn = parts(before, now);
    ASSERT_TRUE(drawn);
    ASSERT_EQ(drawn->size(), 1u);
    // With its 2 px antialiased edge; window pixels count from the bottom: the UI's y = 18..62 of 300 are rows
    // 238..282.
    EXPECT_TRUE(same(drawn->front(), {8, 238, 34, 44}));
}

TEST(FrameParts, AnythingButTheListChangedDrawsTheWholeFrame) {
    const FrameKey before = frame({surface({10, 20, 30, 40})});
    FrameKey now = frame({surface({10, 20, 30, 40}, glm::vec3(0.9f))});
    ASSERT_TRUE(parts(before, now));

    FrameKey otherLight = now;
    otherLight.frame.settings.mapGeneration = 2;
    EXPECT_FALSE(parts(before, otherLight)) << "another environment changes every lit pixel";
    FrameKey diagnostics = before;
    diagnostics.renderer.overlayLines = {"a diagnostic"};
    FrameKey diagnosticsNow = now;
    diagnosticsNow.renderer.overlayLines = diagnostics.renderer.overlayLines;
    EXPECT_FALSE(parts(diagnostics, diagnosticsNow)) << "overlay text is not in the draw list";
    EXPECT_FALSE(parts(before, now, true)) << "nor is an overlay picture";
    EXPECT_FALSE(parts(before, before)) << "nothing changed: nothing to draw in parts";
}

TEST(FrameParts, AChangeOverHalfTheFrameDrawsItWhole) {
    const FrameKey before = frame({surface({0, 0, 300, 200})});  // half the frame
    const FrameKey now = frame({surface({0, 0, 300, 200}, glm::vec3(0.9f))});
    EXPECT_FALSE(parts(before, now));
    const FrameKey smaller = frame({surface({0, 0, 200, 200})});
    const FrameKey smallerNow = frame({surface({0, 0, 200, 200}, glm::vec3(0.9f))});
    EXPECT_TRUE(parts(smaller, smallerNow));
}

}  // namespace
}  // namespace glint
