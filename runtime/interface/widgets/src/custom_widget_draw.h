#pragma once
// A custom widget's draw function run against the draw list: WidgetInstance reads the widget, WidgetCanvas
// turns what it draws into the renderer's commands.
#include "widgets/draw_list.h"
#include "widgets/ui_tree.h"

#include <optional>
#include <vector>

namespace glint {

void addCustomWidget(const UiTree& tree, const Widget& widget, float opacity, std::vector<DrawCommand>& out);

// The focus ring of a custom widget whose type declares its outline (WidgetType::Builder::focusOutline).
std::optional<FocusRing> customFocusRing(const UiTree& tree, const Widget& widget, float opacity);

}  // namespace glint
