#pragma once
// Rows and columns whose children need more room along them than they have: the children run past the container's
// edge (only a scroll view clips), which a narrower window turns into buttons cut off at the screen's edge.
#include "widgets/ui_tree.h"
#include "widgets/widget.h"

#include <glint/Diagnostic.h>

#include <string>
#include <vector>

namespace glint {

struct Overflow {
    WidgetKey container = 0;  // the row or column, whose place UiTree::widgetPlaces holds
    std::string message;
};

// One sentence for each laid-out row or column (not a scroll view, not a wrapping row) whose visible children need
// more than half a pixel beyond its inner extent: "<row id="controls"> is 400 pixels wide inside its padding, and
// its children need 520: they run 120 pixels past its edge (wrap="true" or a <scroll-view> would show them)".
std::vector<Overflow> describeOverflow(const Widget& root);

// The tree's overflows as it was laid out last, each a warning at its container's element (UiTree::widgetPlaces),
// or in `file` without a line where the container has no place: what glint lint, snap and bench print.
std::vector<Diagnostic> overflowWarnings(const UiTree& tree, const std::string& file);

}  // namespace glint
