#pragma once
// Box layout: columns and rows share their main axis among children, stacks overlay them.
#include "widgets/text_measurer.h"
#include "widgets/widget.h"

namespace glint {

// The size a widget asks for when its width or height is Auto; `text` measures labels' and buttons' text, and
// `available` is the width its parent gives it, at which a wrapping label inside it breaks its lines.
MeasuredSize measure(const Widget& widget, const TextMeasurer& text, float available = TextMeasurer::kUnboundedWidth);

// Places `widget` and its descendants inside `available` (the widget's slot in its parent).
void layout(Widget& widget, Rect available, const TextMeasurer& text);

// Places `widget` at exactly `frame`, whatever size it asks for, and lays out its descendants: a list view's row
// in its slot (list_view.h).
void layoutAt(Widget& widget, Rect frame, const TextMeasurer& text);

}  // namespace glint
