#pragma once
// <pages> shows one of its <page> children, the one its `current` names: only that page is hit and focused, and
// only it (and, while a transition runs, the page leaving) is laid out and drawn. A `current` naming no page (a
// value from data not yet set, or a typo the markup check could not see) keeps the page shown before, and before
// any, the first; a value naming no page is reported once.
//
// A change of page moves through the <pages>' `transition` over its `duration` along its `easing`: `slide` pushes
// the leaving page out to the left and brings the new one in from the right when the new page comes later among
// the children (the other way when it comes earlier); `fade` crosses the two; `zoom` moves them along the line of
// sight, as if the pages were panes of glass one behind the other: going forward the leaving page comes toward the
// viewer (grows by kZoomDepth) and fades while the new one rises from behind (from 1 - kZoomDepth), going back the
// other way. Both pages are drawn within the <pages>' frame. Going back to the page leaving before the transition
// ends reverses it from where it is: the pages retrace their way along the same curve, as a Flutter route's
// animation does when the route is popped mid-push. A change to a third page starts a transition of its own.
//
// While a transition runs neither page takes the pointer, as QML's StackView filters its children's presses while
// it is busy: what a page does with the pointer (a slider's value, a text field's caret, a drag) reads it where
// the page is laid out, which mid-slide or mid-zoom is not where it is drawn. The keyboard and the focus work.
#include "widgets/widget.h"

namespace glint {

struct UiTree;

// How much larger or smaller a page is drawn at the start or end of a zoom.
inline constexpr float kZoomDepth = 0.08f;

bool isPages(const Widget& widget);

// The page `pages` shows now; null when it holds none.
const Widget* shownPage(const Widget& pages);

// Whether `child` of `parent` is a page that `parent` does not show (the page leaving counts as not shown).
bool isHiddenPage(const Widget& parent, const Widget& child);

// The page leaving while a transition runs; null when none runs.
const Widget* leavingPage(const Widget& pages);
bool isLeavingPage(const Widget& parent, const Widget& child);

// Records the page shown now as the one to keep while `current` names none; layout calls it.
void settleShownPage(Widget& pages);

// Sets `current` (what the property writes). When the page it names is not the one shown, it is shown; once a
// page has been laid out, the page shown before leaves through the transition and the focus is to move into the
// new page (advancePages moves it). A non-empty name that names no page keeps the page shown, and is reported on
// stderr once per value, with the pages' names and a did-you-mean.
void showPage(Widget& pages, const std::string& name);

// Where a page of a <pages> whose page is changing is drawn: moved by (dx, dy) pixels, scaled about the pages'
// centre, and faded.
struct PagePlacement {
    float dx = 0.0f;
    float dy = 0.0f;
    float scale = 1.0f;
    float opacity = 1.0f;
};
// The placement of the page leaving (`leaving`) or the one arriving, at the transition's present progress.
PagePlacement pagePlacement(const Widget& pages, bool leaving);

// Moves every page transition in the tree `seconds` on, and moves the focus into each newly shown page: to its
// first focusable widget, its ring shown as the focus before it was.
void advancePages(UiTree& tree, double seconds);

}  // namespace glint
