#pragma once
// Rows and columns whose children need more room along them than they have: the children run past the container's
// edge (only a scroll view clips), which a narrower window turns into buttons cut off at the screen's edge.
#include "widgets/widget.h"

#include <string>
#include <vector>

namespace glint {

// One sentence for each laid-out row or column (not a scroll view, not a wrapping row) whose visible children need
// more than half a pixel beyond its inner extent: "<row id="controls"> is 400 pixels wide inside its padding, and
// its children need 520: they run 120 pixels past its edge (wrap="true" or a <scroll-view> would show them)".
std::vector<std::string> describeOverflow(const Widget& root);

}  // namespace glint
