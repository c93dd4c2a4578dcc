#pragma once
// <pages> shows one of its <page> children, the one its `current` names: only that page is laid out, drawn, hit
// and focused. A `current` naming no page (a value from data not yet set, or a typo the markup check could not
// see) keeps the page shown before, and before any, the first.
#include "widgets/widget.h"

namespace glint {

bool isPages(const Widget& widget);

// The page `pages` shows now; null when it holds none.
const Widget* shownPage(const Widget& pages);

// Whether `child` of `parent` is a page that `parent` does not show.
bool isHiddenPage(const Widget& parent, const Widget& child);

// Records the page shown now as the one to keep while `current` names none; layout calls it.
void settleShownPage(Widget& pages);

}  // namespace glint
