// The parts of the scene a change of the draw list reaches (render/command_bounds.h), without GL: they cover where
// each changed command was and is, grow over whatever reads the scene inside them, merge where they meet, take a
// focus ring that comes or goes where it is, and give up on a list whose widgets changed in number.
#include "render/src/command_bounds.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

// Text as the renderer measures it, here without fonts: the box, with the guard's backing when `guarded`, and the
// antialiased edge.
TextReach boxReach(bool guarded) {
    return [guarded](const TextRun& run) {
        const float grow = 2.0f + (guarded ? legibilityHaloReach(run) : 0.0f);
        return Rect{run.box.x - grow, run.box.y - grow, run.box.width + 2.0f * grow, run.box.height + 2.0f * grow};
    };
}

// changedRegions with the lists' reaches measured as boxReach does.
std::optional<std::vector<Rect>> regions(const std::vector<DrawCommand>& before, const std::vector<DrawCommand>& now,
                                         bool guarded) {
    return changedRegions(before, redrawReaches(before, boxReach(guarded), 1.0f), now,
                          redrawReaches(now, boxReach(guarded), 1.0f), guarded);
}

LitSurface surface(Rect rect, float transmission = 0.0f) {
    LitSurface s;
    s.rect = rect;
    s.material.transmission = transmission;
    s.material.frost = transmission > 0.0f ? 0.5f : 0.0f;
    return s;
}

TEST(CommandBounds, AMovedSurfaceReachesWhereItWasAndIs) {
    const std::vector<DrawCommand> before = {surface({0, 0, 400, 300}), surface({10, 10, 20, 20})};
    const std::vector<DrawCommand> near = {surface({0, 0, 400, 300}), surface({20, 10, 20, 20})};
    const std::optional<std::vector<Rect>> parts = regions(before, near, true);
    ASSERT_TRUE(parts);
    ASSERT_EQ(parts->size(), 1u) << "where it was and is overlap: one part";
    EXPECT_FLOAT_EQ((*parts)[0].x, 8.0f);  // its antialiased edge, 2 pixels
    EXPECT_FLOAT_EQ((*parts)[0].y, 8.0f);
    EXPECT_FLOAT_EQ((*parts)[0].width, 34.0f);
    EXPECT_FLOAT_EQ((*parts)[0].height, 24.0f);
    EXPECT_FALSE(regions(near, near, true)) << "nothing changed";
}

TEST(CommandBounds, ChangesApartArePartsApart) {
    // A focus ring that jumps across the frame: where it was and where it is, not the box around both.
    FocusRing ring;
    ring.rect = {10, 10, 40, 20};
    FocusRing moved = ring;
    moved.rect = {300, 200, 40, 20};
    const std::vector<DrawCommand> before = {surface({0, 0, 400, 300}), ring};
    const std::vector<DrawCommand> now = {surface({0, 0, 400, 300}), moved};
    const std::optional<std::vector<Rect>> parts = regions(before, now, true);
    ASSERT_TRUE(parts);
    ASSERT_EQ(parts->size(), 2u);
    EXPECT_TRUE(contains((*parts)[0], boundsOf(ring, 1.0f)));
    EXPECT_TRUE(contains((*parts)[1], boundsOf(moved, 1.0f)));
    EXPECT_FALSE(overlaps((*parts)[0], (*parts)[1]));
}

TEST(CommandBounds, GrowingOverGlassEndsWhereFloatEdgesDoNotAddUp) {
    // A part from x 382.518219 wide 433.381165 united with a reach from 571.509644 wide 449.981506 ends at the reach's
    // edge, yet x + width of the union rounds to just short of it: the part must still count as grown once.
    const FlatFill fill{Rect{382.518219f, 0.0f, 433.381165f, 10.0f}, 0.0f, glm::vec4(1.0f)};
    FlatFill changed = fill;
    changed.color = glm::vec4(0.5f);
    const std::vector<DrawCommand> before{fill, surface({0, 0, 1, 1}, 1.0f)}, now{changed, surface({0, 0, 1, 1}, 1.0f)};
    const Rect glassReach{571.509644f, 0.0f, 449.981506f, 10.0f};
    const std::vector<Rect> reaches{fill.rect, glassReach};
    const std::optional<std::vector<Rect>> parts = changedRegions(before, reaches, now, reaches, false);
    ASSERT_TRUE(parts);
    ASSERT_EQ(parts->size(), 1u);
    EXPECT_FLOAT_EQ((*parts)[0].x, fill.rect.x);
    EXPECT_FLOAT_EQ((*parts)[0].x + (*parts)[0].width, glassReach.x + glassReach.width);
}

TEST(CommandBounds, GlassThatReadsTwoPartsJoinsThem) {
    // Two toggles under one glass panel: the glass reads both, so the parts become one holding it.
    const LitSurface glass = surface({100, 100, 200, 60}, 1.0f);
    const std::vector<DrawCommand> before = {surface({110, 110, 10, 10}), surface({280, 110, 10, 10}), glass};
    const std::vector<DrawCommand> now = {surface({110, 112, 10, 10}), surface({280, 112, 10, 10}), glass};
    const std::optional<std::vector<Rect>> parts = regions(before, now, false);
    ASSERT_TRUE(parts);
    ASSERT_EQ(parts->size(), 1u);
    EXPECT_TRUE(contains((*parts)[0], boundsOf(glass, 1.0f)));
}

TEST(CommandBounds, GlassOverAChangeIsDrawnWholeAndSoIsWhatItReads) {
    // The glass reads 3 sigma (frost 0.5: 12 px) plus its thickness and 2 px around itself: 48 px.
    const LitSurface glass = surface({100, 100, 100, 50}, 1.0f);
    const std::vector<DrawCommand> before = {surface({120, 120, 10, 10}), glass};
    const std::vector<DrawCommand> now = {surface({122, 120, 10, 10}), glass};
    const std::optional<std::vector<Rect>> parts = regions(before, now, false);
    ASSERT_TRUE(parts);
    ASSERT_EQ(parts->size(), 1u);
    EXPECT_TRUE(contains((*parts)[0], boundsOf(glass, 1.0f)));
    EXPECT_LT((*parts)[0].x, boundsOf(glass, 1.0f).x);
}

TEST(CommandBounds, GuardedTextNearAChangeIsIncludedOnlyWhenGuarded) {
    TextRun label;
    label.box = {30, 0, 60, 20};
    label.text = "Volume";
    const std::vector<DrawCommand> before = {surface({0, 0, 28, 20}), label};
    const std::vector<DrawCommand> now = {surface({0, 2, 28, 20}), label};
    // The surface's reach (to x = 30) touches the label's reach, which includes its 6 px backing.
    const std::optional<std::vector<Rect>> guarded = regions(before, now, true);
    const std::optional<std::vector<Rect>> unguarded = regions(before, now, false);
    ASSERT_TRUE(guarded && unguarded);
    ASSERT_EQ(guarded->size(), 1u);
    ASSERT_EQ(unguarded->size(), 1u);
    EXPECT_GT((*guarded)[0].width, 90.0f) << "the guarded label measures what is beneath it";
    EXPECT_LT((*unguarded)[0].width, 40.0f);
}

// A label waits for the end of the frame only when nothing drawn after it touches where it writes, which the
// renderer measures from the shaped text: here 10 px taller than the label's box.
TEST(CommandBounds, TextWaitsOnlyWhenNothingLaterTouchesWhereItWrites) {
    TextRun label;
    label.box = {20, 20, 60, 10};
    label.text = "Tall";
    const auto shaped = [](const TextRun& run) {
        return Rect{run.box.x, run.box.y - 10.0f, run.box.width, run.box.height + 20.0f};
    };
    const std::vector<DrawCommand> apart = {surface({0, 0, 400, 300}), label, surface({200, 20, 20, 20})};
    EXPECT_EQ(deferrableText(apart, redrawReaches(apart, shaped, 1.0f)), (std::vector<bool>{false, true, false}));
    // The surface below misses the box but not the glyphs that reach 10 px beneath it.
    const std::vector<DrawCommand> under = {surface({0, 0, 400, 300}), label, surface({20, 36, 20, 20})};
    EXPECT_EQ(deferrableText(under, redrawReaches(under, shaped, 1.0f)), (std::vector<bool>{false, false, false}));
}

// Pressing a widget gives it the focus: its ring comes, and that is a change where the ring is.
TEST(CommandBounds, AFocusRingThatComesIsAPartWhereItIs) {
    FocusRing ring;
    ring.rect = {300, 200, 40, 20};
    const std::vector<DrawCommand> before = {surface({0, 0, 400, 300}), surface({300, 200, 40, 20})};
    const std::vector<DrawCommand> now = {surface({0, 0, 400, 300}), surface({300, 200, 40, 20}), ring};
    const std::optional<std::vector<Rect>> parts = regions(before, now, true);
    ASSERT_TRUE(parts);
    ASSERT_EQ(parts->size(), 1u);
    EXPECT_TRUE(contains((*parts)[0], boundsOf(ring, 1.0f)));
    EXPECT_LT((*parts)[0].width, 70.0f);
    const std::optional<std::vector<Rect>> gone = regions(now, before, true);
    ASSERT_TRUE(gone);
    EXPECT_TRUE(contains((*gone)[0], boundsOf(ring, 1.0f))) << "and where it went from, when it goes";
}

// A widget that comes (visible turned on) is a part where it is; one that goes, where it was. Commands before
// and after it in the list that stayed as they were are not parts, even where the lists' indices shift.
TEST(CommandBounds, AWidgetThatComesOrGoesIsAPartWhereItIsOrWas) {
    const std::vector<DrawCommand> before = {surface({0, 0, 400, 300}), surface({10, 10, 20, 20}),
                                             surface({300, 200, 40, 20})};
    const std::vector<DrawCommand> now = {surface({0, 0, 400, 300}), surface({10, 10, 20, 20}),
                                          surface({150, 100, 30, 30}), surface({300, 200, 40, 20})};
    const std::optional<std::vector<Rect>> came = regions(before, now, true);
    ASSERT_TRUE(came);
    ASSERT_EQ(came->size(), 1u);
    EXPECT_TRUE(contains((*came)[0], boundsOf(now[2], 1.0f)));
    EXPECT_LT((*came)[0].width, 40.0f) << "only the new widget, not those after it in the list";
    const std::optional<std::vector<Rect>> went = regions(now, before, true);
    ASSERT_TRUE(went);
    ASSERT_EQ(went->size(), 1u);
    EXPECT_TRUE(contains((*went)[0], boundsOf(now[2], 1.0f)));

    // Between the common head and tail everything is a part: here a change beside the new widget.
    std::vector<DrawCommand> changedToo = now;
    changedToo[1] = surface({10, 10, 20, 20}, 0.0f);
    std::get<LitSurface>(changedToo[1]).material.albedo = glm::vec3(0.9f);
    const std::optional<std::vector<Rect>> both = regions(before, changedToo, true);
    ASSERT_TRUE(both);
    EXPECT_EQ(both->size(), 2u) << "the changed widget and the new one, apart";
}

}  // namespace
}  // namespace glint
