#include "widgets/scrolling.h"

#include "widgets/bindings.h"
#include "widgets/custom_widget_type.h"
#include "widgets/events.h"
#include "widgets/list_view.h"
#include "widgets/ui_tree.h"
#include "widgets/widget_states.h"

#include <cmath>
#include <vector>

namespace glint {
namespace {

// The longest step a flick or spring is advanced by at once (their steps are exact; this times the bar).
constexpr double kScrollStepSeconds = 1.0 / 60.0;

struct Offsets {
    float x = 0.0f;
    float y = 0.0f;
    bool operator==(const Offsets&) const = default;
};

Offsets offsetsOf(const Widget& view) { return {view.scroll.x.offset(), view.scroll.y.offset()}; }

void shiftFrames(Widget& widget, float dx, float dy) {
    widget.frame.x += dx;
    widget.frame.y += dy;
    for (auto& child : widget.children) shiftFrames(*child, dx, dy);
}

// The content moved (its position changed, from `before`'s offsets): the laid-out children follow in whole
// pixels as layout would place them, the bar shows, and a changed offset goes to the model and on-scroll.
void contentMoved(UiTree& tree, Widget& view, Offsets before) {
    ScrollState& scroll = view.scroll;
    const float shownX = std::round(scroll.x.position), shownY = std::round(scroll.y.position);
    if (ListView* list = isListView(view) ? listViewOf(tree, view) : nullptr) {
        list->layOutRows();  // the rows that scroll in are taken, those that scroll out recycled
    } else if (shownX != scroll.shown.x || shownY != scroll.shown.y) {
        for (auto& child : view.children) shiftFrames(*child, scroll.shown.x - shownX, scroll.shown.y - shownY);
        scroll.shown = {shownX, shownY};
    }
    scroll.secondsSinceMoved = 0.0;
    const Offsets now = offsetsOf(view);
    if (now == before) return;
    for (const Binding& binding : tree.behaviour.bindings) {
        // Only the offsets: a list view's selected-index is two-way too.
        if (binding.widget != view.key || !binding.twoWay) continue;
        if (binding.property->name != "scroll-x" && binding.property->name != "scroll-y") continue;
        const float value = binding.property->name == "scroll-x" ? now.x : now.y;
        tree.behaviour.model->set(binding.path, static_cast<double>(value));
    }
    dispatch(tree, view, "scroll");
}

void stopAt(ScrollAxis& axis, float position) {
    axis.position = std::clamp(position, 0.0f, axis.range);
    axis.velocity = 0.0f;
    axis.motion = AxisMotion::Still;
}

// Moves the content by (dx, dy) pixels of content motion (the wheel's sense), within its ends.
bool moveContentBy(UiTree& tree, Widget& view, float dx, float dy) {
    ScrollState& scroll = view.scroll;
    const Offsets before = offsetsOf(view);
    const float x = scroll.x.position, y = scroll.y.position;
    if (scroll.scrollsX() && dx != 0.0f) stopAt(scroll.x, scroll.x.offset() - dx);
    if (scroll.scrollsY() && dy != 0.0f) stopAt(scroll.y, scroll.y.offset() - dy);
    if (scroll.x.position == x && scroll.y.position == y) return false;
    contentMoved(tree, view, before);
    return true;
}

// The scroll views from the root down to `target` (the target itself included when it is one).
bool scrollViewsHolding(Widget& widget, const Widget* target, std::vector<Widget*>& path) {
    if (isScrollView(widget)) path.push_back(&widget);
    if (&widget == target) return true;
    for (auto& child : widget.children) {
        if (scrollViewsHolding(*child, target, path)) return true;
    }
    if (isScrollView(widget)) path.pop_back();
    return false;
}

// The drag position along one axis for a pointer `travelled` pixels from the press: within the ends the content
// follows the pointer, past them it stretches a rubber band.
float draggedPosition(const ScrollAxis& axis, float start, float travelled) {
    const float raw = start - travelled;
    const float end = std::clamp(raw, 0.0f, axis.range);
    return end + rubberBand(raw - end, axis.overscrollLimit());
}

// Where a drag resuming on this axis starts: its position, with an overscroll taken back to the drag that shows it.
float resumedStart(const ScrollAxis& axis) {
    const float end = axis.offset();
    return end + unstretched(axis.position - end, axis.overscrollLimit());
}

void addSample(ScrollDrag& drag, PointerSample sample) {
    drag.samples[drag.sampleCount % drag.samples.size()] = sample;
    ++drag.sampleCount;
}

// The pointer's velocity over the samples of the last kFlickSampleSeconds: from the oldest of them to the latest.
void pointerVelocity(const ScrollDrag& drag, float& vx, float& vy) {
    vx = vy = 0.0f;
    const std::size_t count = std::min(drag.sampleCount, drag.samples.size());
    if (count < 2) return;
    const auto at = [&](std::size_t back) { return drag.samples[(drag.sampleCount - 1 - back) % drag.samples.size()]; };
    const PointerSample latest = at(0);
    PointerSample oldest = latest;
    for (std::size_t back = 1; back < count && latest.seconds - at(back).seconds <= kFlickSampleSeconds; ++back) {
        oldest = at(back);
    }
    const double span = latest.seconds - oldest.seconds;
    if (span <= 0.0) return;
    vx = static_cast<float>((latest.x - oldest.x) / span);
    vy = static_cast<float>((latest.y - oldest.y) / span);
}

void ageScrollViews(UiTree& tree, Widget& widget, double seconds) {
    if (isScrollView(widget) && widget.visible) {
        ScrollState& scroll = widget.scroll;
        // In steps of at most a frame, so that a motion that ends within a long update has aged its bar since.
        double left = seconds;
        const Offsets before = offsetsOf(widget);
        bool moved = false;
        while (left > 0.0 && scroll.moving() && scroll.x.motion != AxisMotion::Held && scroll.y.motion != AxisMotion::Held) {
            const double step = std::min(left, kScrollStepSeconds);
            const bool movedX = advance(scroll.x, static_cast<float>(step));
            moved = advance(scroll.y, static_cast<float>(step)) || movedX || moved;
            left -= step;
        }
        if (moved) contentMoved(tree, widget, before);
        if (scroll.moving()) scroll.secondsSinceMoved = 0.0;
        else scroll.secondsSinceMoved += left;
    }
    for (auto& child : widget.children) ageScrollViews(tree, *child, seconds);
}

}  // namespace

bool isScrollView(const Widget& widget) {
    return widget.kind == WidgetKind::ScrollView || widget.kind == WidgetKind::ListView;
}

bool scrollTo(UiTree& tree, Widget& view, float x, float y) {
    return moveContentBy(tree, view, view.scroll.x.offset() - x, view.scroll.y.offset() - y);
}

Widget* scrollViewAt(Widget& widget, float x, float y, bool alongX, bool alongY) {
    if (!widget.visible || !widget.enabled) return nullptr;
    const bool inside = widget.frame.contains(x, y);
    if (isScrollView(widget) && !inside) return nullptr;  // its content is clipped to its frame
    for (auto it = widget.children.rbegin(); it != widget.children.rend(); ++it) {
        if (Widget* hit = scrollViewAt(**it, x, y, alongX, alongY)) return hit;
    }
    const bool takes = (alongX && widget.scroll.scrollsX()) || (alongY && widget.scroll.scrollsY());
    return isScrollView(widget) && inside && takes ? &widget : nullptr;
}

bool handleWheel(UiTree& tree, const WheelEvent& event) {
    Widget* view = scrollViewAt(tree.root, event.x, event.y, event.dx != 0.0f, event.dy != 0.0f);
    return view && moveContentBy(tree, *view, event.dx, event.dy);
}

bool pressScrollContent(UiTree& tree, float x, float y, Widget* control) {
    ScrollDrag& drag = tree.input.scrollDrag;
    drag = ScrollDrag{};
    Widget* view = scrollViewAt(tree.root, x, y, true, true);
    if (!view) return false;
    // A control that takes drags (a slider, a custom type with a drag) keeps them, unless the content under it is
    // moving: then the press catches the content.
    const bool takesDrags =
        control && (control->kind == WidgetKind::Slider || control->kind == WidgetKind::TextField ||
                    (control->customType && control->customType->dragSlot));
    if (takesDrags && !view->scroll.moving()) return false;
    ScrollState& scroll = view->scroll;
    drag.view = view;
    drag.pressedAt = {tree.input.clock, x, y};
    drag.startX = resumedStart(scroll.x);
    drag.startY = resumedStart(scroll.y);
    addSample(drag, drag.pressedAt);
    if (!scroll.moving()) return false;
    // A press on moving content holds it where it is.
    for (ScrollAxis* axis : {&scroll.x, &scroll.y}) {
        axis->velocity = 0.0f;
        axis->motion = AxisMotion::Held;
    }
    return true;
}

bool dragScrollContent(UiTree& tree, float x, float y) {
    ScrollDrag& drag = tree.input.scrollDrag;
    if (!drag.view) return false;
    Widget& view = *drag.view;
    ScrollState& scroll = view.scroll;
    addSample(drag, {tree.input.clock, x, y});
    const float travelledX = scroll.scrollsX() ? x - drag.pressedAt.x : 0.0f;
    const float travelledY = scroll.scrollsY() ? y - drag.pressedAt.y : 0.0f;
    if (!drag.dragging) {
        if (std::max(std::abs(travelledX), std::abs(travelledY)) < kScrollDragSlop) return false;
        drag.dragging = true;
        // The press becomes a drag of the content: the control under it is not clicked.
        InputState& input = tree.input;
        if (input.pressed) setInteractionState(tree, *input.pressed, InteractionState::Pressed, false);
        input.pressed = nullptr;
        input.dragging = false;
    }
    const Offsets before = offsetsOf(view);
    const float x0 = scroll.x.position, y0 = scroll.y.position;
    if (scroll.scrollsX()) {
        scroll.x.position = draggedPosition(scroll.x, drag.startX, travelledX);
        scroll.x.motion = AxisMotion::Held;
    }
    if (scroll.scrollsY()) {
        scroll.y.position = draggedPosition(scroll.y, drag.startY, travelledY);
        scroll.y.motion = AxisMotion::Held;
    }
    if (scroll.x.position == x0 && scroll.y.position == y0) return true;
    contentMoved(tree, view, before);
    return true;
}

bool releaseScrollContent(UiTree& tree, float x, float y, bool withVelocity) {
    ScrollDrag& drag = tree.input.scrollDrag;
    if (!drag.view) return false;
    Widget& view = *drag.view;
    ScrollState& scroll = view.scroll;
    const bool held = scroll.x.motion == AxisMotion::Held || scroll.y.motion == AxisMotion::Held;
    addSample(drag, {tree.input.clock, x, y});
    float vx = 0.0f, vy = 0.0f;
    if (withVelocity && drag.dragging) pointerVelocity(drag, vx, vy);
    // The content moves against the pointer's position: a pointer moving up scrolls it on.
    if (scroll.x.motion == AxisMotion::Held) release(scroll.x, -vx);
    if (scroll.y.motion == AxisMotion::Held) release(scroll.y, -vy);
    drag = ScrollDrag{};
    if (held) scroll.secondsSinceMoved = 0.0;
    return held;
}

bool scrollByKey(UiTree& tree, NavigationKey key) {
    std::vector<Widget*> views;
    if (!tree.input.focused || !scrollViewsHolding(tree.root, tree.input.focused, views) || views.empty()) return false;
    Widget& view = *views.back();
    const ScrollState& scroll = view.scroll;
    const float page = std::max(scroll.y.viewport - kScrollLinePixels, kScrollLinePixels);
    const float pageX = std::max(scroll.x.viewport - kScrollLinePixels, kScrollLinePixels);
    // In the wheel's sense: the content's motion.
    float dx = 0.0f, dy = 0.0f;
    switch (key) {
        case NavigationKey::Up: dy = kScrollLinePixels; break;
        case NavigationKey::Down: dy = -kScrollLinePixels; break;
        case NavigationKey::Left: dx = kScrollLinePixels; break;
        case NavigationKey::Right: dx = -kScrollLinePixels; break;
        case NavigationKey::PageUp: (scroll.scrollsY() ? dy : dx) = scroll.scrollsY() ? page : pageX; break;
        case NavigationKey::PageDown: (scroll.scrollsY() ? dy : dx) = -(scroll.scrollsY() ? page : pageX); break;
        case NavigationKey::Home: (scroll.scrollsY() ? dy : dx) = scroll.scrollsY() ? scroll.y.offset() : scroll.x.offset(); break;
        case NavigationKey::End:
            (scroll.scrollsY() ? dy : dx) = scroll.scrollsY() ? scroll.y.offset() - scroll.y.range
                                                              : scroll.x.offset() - scroll.x.range;
            break;
        default: return false;
    }
    if ((dx != 0.0f && !scroll.scrollsX()) || (dy != 0.0f && !scroll.scrollsY())) return false;
    moveContentBy(tree, view, dx, dy);
    return true;  // the view took the key, even at its end
}

bool scrollIntoView(UiTree& tree, Widget& widget) {
    std::vector<Widget*> views;
    if (!scrollViewsHolding(tree.root, &widget, views)) return false;
    bool moved = false;
    for (auto it = views.rbegin(); it != views.rend(); ++it) {
        Widget& view = **it;
        if (&view == &widget) continue;
        const Rect& f = widget.frame;
        const Rect viewport{view.frame.x + view.padding, view.frame.y + view.padding,
                            view.frame.width - 2.0f * view.padding, view.frame.height - 2.0f * view.padding};
        // The least motion that shows the whole frame, or its start when it is larger than the viewport.
        const auto needed = [](float start, float extent, float viewStart, float viewExtent) {
            if (start < viewStart) return viewStart - start;
            const float past = start + extent - (viewStart + viewExtent);
            return past > 0.0f ? -std::min(past, start - viewStart) : 0.0f;
        };
        const float dx = view.scroll.scrollsX() ? needed(f.x, f.width, viewport.x, viewport.width) : 0.0f;
        const float dy = view.scroll.scrollsY() ? needed(f.y, f.height, viewport.y, viewport.height) : 0.0f;
        if (dx != 0.0f || dy != 0.0f) moved = moveContentBy(tree, view, dx, dy) || moved;
    }
    return moved;
}

void advanceScrolling(UiTree& tree, double seconds) {
    tree.input.clock += seconds;
    ageScrollViews(tree, tree.root, seconds);
}

bool isScrolling(const Widget& widget) {
    if (isScrollView(widget) && widget.visible && (widget.scroll.moving() || widget.scroll.barOpacity() > 0.0f)) {
        return true;
    }
    for (const auto& child : widget.children) {
        if (isScrolling(*child)) return true;
    }
    return false;
}

}  // namespace glint
