#pragma once
// Box layout: columns and rows share their main axis among children, stacks overlay them.
#include "widget.h"

namespace glint {

// The size a widget asks for when its width or height is Auto.
struct MeasuredSize {
    float width = 0.0f;
    float height = 0.0f;
};
MeasuredSize measure(const Widget& widget);

// Places `widget` and its descendants inside `available` (the widget's slot in its parent).
void layout(Widget& widget, Rect available);

}  // namespace glint
