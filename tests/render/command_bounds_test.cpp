// The part of the scene a change of the draw list reaches (render/command_bounds.h), without GL: it covers where
// the changed command was and is, grows over whatever reads the scene inside it, and gives up on a list whose
// length changed.
#include "render/command_bounds.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

LitSurface surface(Rect rect, float transmission = 0.0f) {
    LitSurface s;
    s.rect = rect;
    s.material.transmission = transmission;
    s.material.frost = transmission > 0.0f ? 0.5f : 0.0f;
    return s;
}

TEST(CommandBounds, AMovedSurfaceReachesWhereItWasAndIs) {
    const std::vector<DrawCommand> before = {surface({0, 0, 400, 300}), surface({10, 10, 20, 20})};
    const std::vector<DrawCommand> now = {surface({0, 0, 400, 300}), surface({50, 10, 20, 20})};
    const std::optional<Rect> region = changedRegion(before, now, true);
    ASSERT_TRUE(region);
    EXPECT_FLOAT_EQ(region->x, 8.0f);  // its antialiased edge, 2 pixels
    EXPECT_FLOAT_EQ(region->y, 8.0f);
    EXPECT_FLOAT_EQ(region->width, 64.0f);
    EXPECT_FLOAT_EQ(region->height, 24.0f);
    EXPECT_FALSE(changedRegion(now, now, true)) << "nothing changed";
}

TEST(CommandBounds, GlassOverAChangeIsDrawnWholeAndSoIsWhatItReads) {
    // The glass reads 3 sigma (frost 0.5: 12 px) plus its thickness and 2 px around itself: 48 px.
    const LitSurface glass = surface({100, 100, 100, 50}, 1.0f);
    const std::vector<DrawCommand> before = {surface({120, 120, 10, 10}), glass};
    const std::vector<DrawCommand> now = {surface({122, 120, 10, 10}), glass};
    const std::optional<Rect> region = changedRegion(before, now, false);
    ASSERT_TRUE(region);
    EXPECT_TRUE(contains(*region, boundsOf(glass)));
    EXPECT_LT(region->x, boundsOf(glass).x);
}

TEST(CommandBounds, GuardedTextNearAChangeIsIncludedOnlyWhenGuarded) {
    TextRun label;
    label.box = {30, 0, 60, 20};
    label.text = "Volume";
    const std::vector<DrawCommand> before = {surface({0, 0, 28, 20}), label};
    const std::vector<DrawCommand> now = {surface({0, 2, 28, 20}), label};
    // The surface's reach (to x = 30) touches the label's reach, which includes its 6 px backing.
    const std::optional<Rect> guarded = changedRegion(before, now, true);
    const std::optional<Rect> unguarded = changedRegion(before, now, false);
    ASSERT_TRUE(guarded && unguarded);
    EXPECT_GT(guarded->width, 90.0f) << "the guarded label measures what is beneath it";
    EXPECT_LT(unguarded->width, 40.0f);
}

TEST(CommandBounds, AWidgetThatComesOrGoesRedrawsEverything) {
    const std::vector<DrawCommand> before = {surface({0, 0, 10, 10})};
    const std::vector<DrawCommand> now = {surface({0, 0, 10, 10}), surface({20, 0, 10, 10})};
    EXPECT_FALSE(changedRegion(before, now, true));
}

}  // namespace
}  // namespace glint
