#pragma once
// Scroll views in the tree: a wheel, a pointer drag and its flick, keys and the focus move the content; time runs
// its motion (scroll_motion.h); each move shifts the laid-out content, writes scroll-x and scroll-y back through
// two-way bindings and calls on-scroll.
#include <glint/Input.h>

#include "widgets/widget.h"

namespace glint {

struct UiTree;

// A pointer drag of a scroll view's content starts once the pointer has moved this far (pixels) along an axis
// the view scrolls; until then the press may still be a click of the control under it.
inline constexpr float kScrollDragSlop = 8.0f;
// A flick's velocity is the pointer's over the samples of the last kFlickSampleSeconds before the release.
inline constexpr double kFlickSampleSeconds = 0.1;
// The arrow keys scroll by a line; Page Up and Down by the viewport less a line.
inline constexpr float kScrollLinePixels = 40.0f;

// A <scroll-view>, or a <list-view>, which scrolls as one does.
bool isScrollView(const Widget& widget);

// The innermost visible, enabled scroll view at (x, y) that scrolls along x (when `alongX`) or y (`alongY`).
Widget* scrollViewAt(Widget& root, float x, float y, bool alongX, bool alongY);

// The wheel or trackpad: the innermost scroll view under the pointer that scrolls along the delta moves its
// content by the delta, held within its ends. True when the content moved.
bool handleWheel(UiTree& tree, const WheelEvent& event);

// A pointer press, move and release as a scroll view sees them; handlePointer (input.cpp) calls these before it
// treats the event as its controls do. A press on a control that takes drags (a slider, a custom type with a
// drag) is the control's. Press: true when it caught moving content. Move: true when it moved the content; past
// the slop it takes the press from the control under it. Release (and leave): true when it let go of content it
// held.
bool pressScrollContent(UiTree& tree, float x, float y, Widget* control);
bool dragScrollContent(UiTree& tree, float x, float y);
bool releaseScrollContent(UiTree& tree, float x, float y, bool withVelocity);

// The arrows, Page Up and Down, Home and End on the innermost scroll view that is or holds the focused widget.
// False when none takes the key.
bool scrollByKey(UiTree& tree, NavigationKey key);

// Moves the view's content to offsets (x, y), held within its ends, as a wheel would. True when it moved.
bool scrollTo(UiTree& tree, Widget& view, float x, float y);

// Scrolls every scroll view that holds `widget` (innermost first) by the least that brings its frame into view.
bool scrollIntoView(UiTree& tree, Widget& widget);

// Runs flicks and springs `seconds` on and ages the scroll bars.
void advanceScrolling(UiTree& tree, double seconds);

// Whether any scroll view's content or bar is still moving (a frame loop may sleep when none is).
bool isScrolling(const Widget& root);

}  // namespace glint
