#include "widgets/layout.h"

#include "widgets/custom_widget_type.h"
#include "widgets/pages.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

// Within the widget's min- and max- bounds; a max below the min wins, as the tighter promise.
float boundedWidth(const Widget& w, float width) { return std::min(std::max(width, w.minWidth), w.maxWidth); }
float boundedHeight(const Widget& w, float height) { return std::min(std::max(height, w.minHeight), w.maxHeight); }
MeasuredSize bounded(const Widget& w, MeasuredSize size) { return {boundedWidth(w, size.width), boundedHeight(w, size.height)}; }

// A label that fits the width it is given: one that wraps, and one whose max-lines cuts its single line with an
// ellipsis (CSS's nowrap with text-overflow: ellipsis). Any other label is as wide as its text, whatever it is given.
bool fitsItsWidth(const Widget& widget) {
    return widget.kind == WidgetKind::Label && (widget.wrap || widget.maxLines > 0.0f);
}

// Such a label is as wide as its longest unbroken line where the width allows, else the width given it (its own, or
// `available` from its parent; with none given, its whole line, as CSS's max-content), within its min- and max-width,
// and as tall as its lines set at that width.
MeasuredSize fittedLabelSize(const Widget& label, float available, const TextMeasurer& text) {
    const ParagraphStyle style = paragraphStyle(label);
    const float given = label.width.unit == Length::Unit::Pixels ? label.width.value : available;
    const float natural = text.measure(label.text, style).width;
    const float width = boundedWidth(label, std::min(natural, given));
    return {width, text.measure(label.text, style, width).height};
}

// What a widget asks for when the markup gives it no size; labels fit their text.
MeasuredSize intrinsicSize(const Widget& widget, float available, const TextMeasurer& text) {
    switch (widget.kind) {
        case WidgetKind::Button:
            return {std::max(160.0f, text.measure(widget.text, paragraphStyle(widget)).width + 48.0f), 48.0f};
        case WidgetKind::Toggle: return {64.0f, 32.0f};
        case WidgetKind::Slider: return {240.0f, 32.0f};
        case WidgetKind::TextField:
            return {240.0f, std::ceil(text.measure("", paragraphStyle(widget)).height + 2.0f * widget.padding)};
        case WidgetKind::Model: return {160.0f, 160.0f};
        case WidgetKind::Image: return {128.0f, 128.0f};
        case WidgetKind::Label:
            return fitsItsWidth(widget) ? fittedLabelSize(widget, available, text)
                                        : text.measure(widget.text, paragraphStyle(widget));
        case WidgetKind::Custom: return {widget.customType->width, widget.customType->height};
        default: return {0.0f, 0.0f};
    }
}

// A scroll view lays its children out as a column when it scrolls vertically, a row when horizontally, and as a
// stack when both ways.
bool isColumn(const Widget& w) {
    return w.kind == WidgetKind::Column || (w.kind == WidgetKind::ScrollView && w.scroll.direction == ScrollDirection::Vertical);
}
bool isRow(const Widget& w) {
    return w.kind == WidgetKind::Row || (w.kind == WidgetKind::ScrollView && w.scroll.direction == ScrollDirection::Horizontal);
}

// A length resolved against the parent's extent; Fill and Auto resolve later (Fill by the container).
float resolve(const Length& length, float parentExtent, float measured) {
    switch (length.unit) {
        case Length::Unit::Pixels: return length.value;
        case Length::Unit::Percent: return parentExtent * length.value / 100.0f;
        case Length::Unit::Fill: return parentExtent;
        case Length::Unit::Auto: return measured;
    }
    return measured;
}

float fixedOrMeasured(const Length& length, float measured) {
    return length.unit == Length::Unit::Pixels ? length.value : measured;
}

float alignedOffset(Alignment alignment, float space, float size) {
    switch (alignment) {
        case Alignment::Start: return 0.0f;
        case Alignment::Center: return (space - size) * 0.5f;
        case Alignment::End: return space - size;
    }
    return 0.0f;
}

}  // namespace

namespace {

// How deep a wrapping row's lines are at `width`: the lines arrangeLine breaks the children into, `spacing` apart.
float wrappedDepth(const std::vector<MeasuredSize>& sizes, float width, float spacing) {
    float depth = 0.0f, lineWidth = 0.0f, lineDepth = 0.0f;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        if (i > 0 && lineWidth + spacing + sizes[i].width > width) {
            depth += lineDepth + spacing;
            lineWidth = 0.0f;
            lineDepth = 0.0f;
        }
        lineWidth += (lineWidth > 0.0f ? spacing : 0.0f) + sizes[i].width;
        lineDepth = std::max(lineDepth, sizes[i].height);
    }
    return depth + lineDepth;
}

// What a container's children ask for together, with its padding. A wrapping row of a fixed width asks for the
// depth of its lines at that width. Its children are measured at the width inside it (its own, or `available`), a
// grid's at a cell's, which is what wrapping labels break their lines at.
MeasuredSize measureContent(const Widget& widget, float available, const TextMeasurer& text) {
    MeasuredSize content;
    int visibleChildren = 0;
    std::vector<MeasuredSize> sizes;
    float inside = std::max(boundedWidth(widget, fixedOrMeasured(widget.width, available)) - 2.0f * widget.padding, 0.0f);
    if (widget.kind == WidgetKind::Grid) {
        const float columns = static_cast<float>(std::max(widget.columns, 1));
        inside = std::max(inside - widget.spacing * (columns - 1.0f), 0.0f) / columns;
    }
    for (const auto& child : widget.children) {
        if (!child->visible) continue;
        const MeasuredSize size = measure(*child, text, inside);
        sizes.push_back(size);
        ++visibleChildren;
        if (isColumn(widget)) {
            content.width = std::max(content.width, size.width);
            content.height += size.height;
        } else if (isRow(widget)) {
            content.width += size.width;
            content.height = std::max(content.height, size.height);
        } else if (widget.kind == WidgetKind::Grid) {
            content.width = std::max(content.width, size.width);  // the widest cell, times the columns below
            content.height = std::max(content.height, size.height);
        } else {
            content.width = std::max(content.width, size.width);
            content.height = std::max(content.height, size.height);
        }
    }
    const float gaps = widget.spacing * static_cast<float>(std::max(visibleChildren - 1, 0));
    if (isColumn(widget)) content.height += gaps;
    if (isRow(widget)) content.width += gaps;
    if (isRow(widget) && widget.wrap && widget.width.unit == Length::Unit::Pixels) {
        content.width = std::max(widget.width.value - 2.0f * widget.padding, 0.0f);
        content.height = wrappedDepth(sizes, content.width, widget.spacing);
    }
    if (widget.kind == WidgetKind::Grid) {
        const int columns = std::max(widget.columns, 1);
        const int rows = (visibleChildren + columns - 1) / columns;
        content.width = content.width * static_cast<float>(columns) + widget.spacing * static_cast<float>(columns - 1);
        content.height = content.height * static_cast<float>(rows) + widget.spacing * static_cast<float>(std::max(rows - 1, 0));
    }
    content.width += 2.0f * widget.padding;
    content.height += 2.0f * widget.padding;
    if (widget.customType) {  // a custom type that holds children is at least its declared size
        content.width = std::max(content.width, widget.customType->width);
        content.height = std::max(content.height, widget.customType->height);
    }
    return content;
}

}  // namespace

MeasuredSize measure(const Widget& widget, const TextMeasurer& text, float available) {
    // A list view asks for nothing of its rows: it is as large as its width and height say.
    const bool content = widget.isContainer() && widget.kind != WidgetKind::ListView;
    const MeasuredSize asked = content ? measureContent(widget, available, text) : intrinsicSize(widget, available, text);
    return bounded(widget, {fixedOrMeasured(widget.width, asked.width), fixedOrMeasured(widget.height, asked.height)});
}

namespace {

// The widget is measured at the width it will get where that does not depend on its content (a percentage or a
// fill share of the parent's width), so that wrapping text inside it breaks there.
MeasuredSize resolvedSize(const Widget& widget, float parentWidth, float parentHeight, const TextMeasurer& text) {
    const float given = widget.width.unit == Length::Unit::Auto ? parentWidth : resolve(widget.width, parentWidth, 0.0f);
    const MeasuredSize measured = measure(widget, text, boundedWidth(widget, given));
    return bounded(widget, {resolve(widget.width, parentWidth, measured.width),
                            resolve(widget.height, parentHeight, measured.height)});
}

// The height a wrapping label asks for at the width a fill share gave it.
float heightAtWidth(const Widget& widget, float width, float parentHeight, const TextMeasurer& text) {
    return boundedHeight(widget, resolve(widget.height, parentHeight, measure(widget, text, width).height));
}

void place(Widget& widget, Rect frame, const TextMeasurer& text);

void arrangeStack(const Widget& stack, const std::vector<Widget*>& children, Rect inner, const TextMeasurer& text) {
    for (Widget* child : children) {
        const MeasuredSize size = resolvedSize(*child, inner.width, inner.height, text);
        place(*child,
              {inner.x + alignedOffset(stack.alignment, inner.width, size.width),
               inner.y + alignedOffset(stack.alignment, inner.height, size.height), size.width, size.height},
              text);
    }
}

struct LineSlot {
    Widget* child;
    float main;   // along the line
    float cross;  // across it
};

// One line of children along [start, start + extent): fixed and auto children take their size, fill children share
// what is left equally (each held within its min- and max- bounds), and what is still left over places them as
// `justify` says. The children sit in a band `crossExtent` deep at `crossStart`, aligned in it as `align` says.
void arrangeSlots(const Widget& line, std::vector<LineSlot>& slots, float start, float extent, float crossStart,
                  float crossExtent, const TextMeasurer& text) {
    const bool column = isColumn(line);
    auto mainLength = [column](const Widget& w) -> const Length& { return column ? w.height : w.width; };
    auto mainBounded = [column](const Widget& w, float size) { return column ? boundedHeight(w, size) : boundedWidth(w, size); };
    const float gaps = line.spacing * static_cast<float>(std::max<std::size_t>(slots.size(), 1) - 1);
    float used = gaps;
    int fillCount = 0;
    for (const LineSlot& slot : slots) {
        if (mainLength(*slot.child).unit == Length::Unit::Fill) {
            ++fillCount;
        } else {
            used += slot.main;
        }
    }
    const float fillShare = fillCount > 0 ? std::max(extent - used, 0.0f) / static_cast<float>(fillCount) : 0.0f;
    float total = gaps;
    for (LineSlot& slot : slots) {
        if (mainLength(*slot.child).unit == Length::Unit::Fill) {
            slot.main = mainBounded(*slot.child, fillShare);
            if (!column && fitsItsWidth(*slot.child)) slot.cross = heightAtWidth(*slot.child, slot.main, crossExtent, text);
        }
        total += slot.main;
    }
    const float spare = std::max(extent - total, 0.0f);
    float cursor = start, between = line.spacing;
    switch (line.justification) {
        case Justification::Start: break;
        case Justification::Center: cursor += spare * 0.5f; break;
        case Justification::End: cursor += spare; break;
        case Justification::SpaceBetween:
            if (slots.size() > 1) between += spare / static_cast<float>(slots.size() - 1);
            break;
    }
    for (const LineSlot& slot : slots) {
        const float crossOffset = crossStart + alignedOffset(line.alignment, crossExtent, slot.cross);
        place(*slot.child, column ? Rect{crossOffset, cursor, slot.cross, slot.main}
                                  : Rect{cursor, crossOffset, slot.main, slot.cross}, text);
        cursor += slot.main + between;
    }
}

// A row or column lays its children out on one line; a wrapping row starts a further line below (`spacing` apart)
// whenever the next child would run past its width, each line as deep as its deepest child.
void arrangeLine(const Widget& line, const std::vector<Widget*>& children, Rect inner, const TextMeasurer& text) {
    const bool column = isColumn(line);
    std::vector<LineSlot> slots;
    for (Widget* child : children) {
        const MeasuredSize size = resolvedSize(*child, inner.width, inner.height, text);
        slots.push_back({child, column ? size.height : size.width, column ? size.width : size.height});
    }
    if (column || !line.wrap) {
        arrangeSlots(line, slots, column ? inner.y : inner.x, column ? inner.height : inner.width,
                     column ? inner.x : inner.y, column ? inner.width : inner.height, text);
        return;
    }
    float top = inner.y;
    for (std::size_t first = 0; first < slots.size();) {
        std::size_t end = first + 1;
        float width = slots[first].main;
        while (end < slots.size() && width + line.spacing + slots[end].main <= inner.width) {
            width += line.spacing + slots[end].main;
            ++end;
        }
        std::vector<LineSlot> lineSlots(slots.begin() + static_cast<std::ptrdiff_t>(first),
                                        slots.begin() + static_cast<std::ptrdiff_t>(end));
        float depth = 0.0f;
        for (const LineSlot& slot : lineSlots) depth = std::max(depth, slot.cross);
        arrangeSlots(line, lineSlots, inner.x, inner.width, top, depth, text);
        top += depth + line.spacing;
        first = end;
    }
}

// Equal-width columns; each row is as tall as its tallest cell; children align within their cells.
void arrangeGrid(const Widget& grid, const std::vector<Widget*>& children, Rect inner, const TextMeasurer& text) {
    const int columns = std::max(grid.columns, 1);
    const float cellWidth =
        std::max(inner.width - grid.spacing * static_cast<float>(columns - 1), 0.0f) / static_cast<float>(columns);
    float rowTop = inner.y;
    for (std::size_t rowStart = 0; rowStart < children.size(); rowStart += static_cast<std::size_t>(columns)) {
        const std::size_t rowEnd = std::min(children.size(), rowStart + static_cast<std::size_t>(columns));
        float rowHeight = 0.0f;
        for (std::size_t i = rowStart; i < rowEnd; ++i) {
            rowHeight = std::max(rowHeight, resolvedSize(*children[i], cellWidth, inner.height, text).height);
        }
        for (std::size_t i = rowStart; i < rowEnd; ++i) {
            const MeasuredSize size = resolvedSize(*children[i], cellWidth, rowHeight, text);
            const float cellX = inner.x + static_cast<float>(i - rowStart) * (cellWidth + grid.spacing);
            place(*children[i], {cellX + alignedOffset(grid.alignment, cellWidth, size.width),
                                 rowTop + alignedOffset(grid.alignment, rowHeight, size.height), size.width,
                                 size.height}, text);
        }
        rowTop += rowHeight + grid.spacing;
    }
}

// A scroll view's content is as large as its children ask for along the axes it scrolls (and at least the
// viewport, the view's inner rectangle), as large as the viewport along the others, and is placed shifted by the
// scroll position in whole pixels. The axes learn their range and viewport here; a view at rest whose content
// shrank stays within its ends.
Rect scrolledContent(Widget& view, Rect inner, const TextMeasurer& text) {
    ScrollState& scroll = view.scroll;
    const MeasuredSize asked = measureContent(view, view.frame.width, text);
    const float width = scroll.scrollsX() ? std::max(asked.width - 2.0f * view.padding, inner.width) : inner.width;
    const float height = scroll.scrollsY() ? std::max(asked.height - 2.0f * view.padding, inner.height) : inner.height;
    const auto settle = [](ScrollAxis& axis, float viewport, float extent) {
        axis.viewport = viewport;
        axis.range = extent - viewport;
        if (axis.motion == AxisMotion::Still) axis.position = axis.offset();
    };
    settle(scroll.x, inner.width, width);
    settle(scroll.y, inner.height, height);
    scroll.shown = {std::round(scroll.x.position), std::round(scroll.y.position)};
    return {inner.x - scroll.shown.x, inner.y - scroll.shown.y, width, height};
}

void place(Widget& widget, Rect frame, const TextMeasurer& text) {
    widget.frame = frame;
    if (!widget.isContainer()) return;
    Rect inner{frame.x + widget.padding, frame.y + widget.padding, std::max(frame.width - 2.0f * widget.padding, 0.0f),
               std::max(frame.height - 2.0f * widget.padding, 0.0f)};
    if (widget.kind == WidgetKind::ScrollView) inner = scrolledContent(widget, inner, text);
    if (isPages(widget)) settleShownPage(widget);
    if (widget.kind == WidgetKind::ListView) return;  // its rows are placed by the list view (list_view.h)
    std::vector<Widget*> visible;
    for (auto& child : widget.children) {
        if (child->visible && (!isHiddenPage(widget, *child) || isLeavingPage(widget, *child))) {
            visible.push_back(child.get());
        }
    }
    const bool stacked = widget.kind == WidgetKind::Stack || widget.kind == WidgetKind::GlassPanel ||
                         widget.kind == WidgetKind::Custom || widget.kind == WidgetKind::Pages ||
                         widget.kind == WidgetKind::Page || widget.kind == WidgetKind::GlassGroup ||
                         (widget.kind == WidgetKind::ScrollView && widget.scroll.direction == ScrollDirection::Both);
    if (stacked) {
        arrangeStack(widget, visible, inner, text);
    } else if (widget.kind == WidgetKind::Grid) {
        arrangeGrid(widget, visible, inner, text);
    } else {
        arrangeLine(widget, visible, inner, text);
    }
}

}  // namespace

void layoutAt(Widget& widget, Rect frame, const TextMeasurer& text) { place(widget, frame, text); }

void layout(Widget& widget, Rect available, const TextMeasurer& text) {
    const MeasuredSize size = resolvedSize(widget, available.width, available.height, text);
    place(widget, {available.x, available.y, size.width, size.height}, text);
}

}  // namespace glint
