#pragma once
// The scale policy of <ui scale> (glint/Ui.h, ScalePolicy): the area in UI units the widgets are laid out in, where
// those units land in the framebuffer, and the draw list carried from UI units into framebuffer pixels, so that the
// renderer draws shapes and rasterises glyphs at the size they have on the screen.
#include <glint/Input.h>
#include <glint/Ui.h>

#include "widgets/draw_list.h"

#include <vector>

namespace glint {

struct ScaledArea {
    Rect area;  // in UI units, from (0, 0)
    UiTransform transform;
};

// Where a UI declared at `declared` UI units goes in a framebuffer of `framebuffer` pixels on a device with
// `devicePixelRatio` pixels per point.
ScaledArea scaledArea(ScalePolicy policy, PixelSize declared, PixelSize framebuffer, float devicePixelRatio);

// Every position and length of `commands` (rectangles, corner radii, bevels, font sizes, lift, relief and bump
// depths) from UI units into framebuffer pixels; colours, opacities and slopes stay as they are.
void toFramebufferPixels(std::vector<DrawCommand>& commands, const UiTransform& transform);

// A pointer event in framebuffer pixels as the point it is in UI units; a wheel's movement too.
PointerEvent toUiUnits(PointerEvent event, const UiTransform& transform);
WheelEvent toUiUnits(WheelEvent event, const UiTransform& transform);

}  // namespace glint
