#include "widgets/layout.h"

#include "widgets/custom_widget_type.h"
#include "widgets/pages.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

// What a widget asks for when the markup gives it no size; labels fit their text.
MeasuredSize intrinsicSize(const Widget& widget, const TextMeasurer& text) {
    switch (widget.kind) {
        case WidgetKind::Button:
            return {std::max(160.0f, text.measure(widget.text, widget.fontSize).width + 48.0f), 48.0f};
        case WidgetKind::Toggle: return {64.0f, 32.0f};
        case WidgetKind::Slider: return {240.0f, 32.0f};
        case WidgetKind::Model: return {160.0f, 160.0f};
        case WidgetKind::Image: return {128.0f, 128.0f};
        case WidgetKind::Label: return text.measure(widget.text, widget.fontSize);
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

// What a container's children ask for together, with its padding.
MeasuredSize measureContent(const Widget& widget, const TextMeasurer& text) {
    MeasuredSize content;
    int visibleChildren = 0;
    for (const auto& child : widget.children) {
        if (!child->visible) continue;
        const MeasuredSize size = measure(*child, text);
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

MeasuredSize measure(const Widget& widget, const TextMeasurer& text) {
    // A list view asks for nothing of its rows: it is as large as its width and height say.
    if (!widget.isContainer() || widget.kind == WidgetKind::ListView) {
        const MeasuredSize intrinsic = intrinsicSize(widget, text);
        return {fixedOrMeasured(widget.width, intrinsic.width), fixedOrMeasured(widget.height, intrinsic.height)};
    }
    const MeasuredSize content = measureContent(widget, text);
    return {fixedOrMeasured(widget.width, content.width), fixedOrMeasured(widget.height, content.height)};
}

namespace {

MeasuredSize resolvedSize(const Widget& widget, float parentWidth, float parentHeight, const TextMeasurer& text) {
    const MeasuredSize measured = measure(widget, text);
    return {resolve(widget.width, parentWidth, measured.width), resolve(widget.height, parentHeight, measured.height)};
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

// Main axis: fixed and auto children take their size, fill children share what is left equally.
void arrangeLine(const Widget& line, const std::vector<Widget*>& children, Rect inner, const TextMeasurer& text) {
    const bool column = isColumn(line);
    const float mainExtent = column ? inner.height : inner.width;
    const float crossExtent = column ? inner.width : inner.height;
    auto mainLength = [column](const Widget& w) -> const Length& { return column ? w.height : w.width; };

    float used = line.spacing * static_cast<float>(std::max<std::size_t>(children.size(), 1) - 1);
    int fillCount = 0;
    for (const Widget* child : children) {
        if (mainLength(*child).unit == Length::Unit::Fill) {
            ++fillCount;
        } else {
            const MeasuredSize size = resolvedSize(*child, inner.width, inner.height, text);
            used += column ? size.height : size.width;
        }
    }
    const float fillShare = fillCount > 0 ? std::max(mainExtent - used, 0.0f) / static_cast<float>(fillCount) : 0.0f;

    float cursor = column ? inner.y : inner.x;
    for (Widget* child : children) {
        const MeasuredSize size = resolvedSize(*child, inner.width, inner.height, text);
        const float mainSize = mainLength(*child).unit == Length::Unit::Fill ? fillShare
                                                                               : (column ? size.height : size.width);
        const float crossSize = column ? size.width : size.height;
        const float crossOffset = alignedOffset(line.alignment, crossExtent, crossSize);
        place(*child, column ? Rect{inner.x + crossOffset, cursor, crossSize, mainSize}
                             : Rect{cursor, inner.y + crossOffset, mainSize, crossSize}, text);
        cursor += mainSize + line.spacing;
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
    const MeasuredSize asked = measureContent(view, text);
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
        if (child->visible && !isHiddenPage(widget, *child)) visible.push_back(child.get());
    }
    const bool stacked = widget.kind == WidgetKind::Stack || widget.kind == WidgetKind::GlassPanel ||
                         widget.kind == WidgetKind::Custom || widget.kind == WidgetKind::Pages ||
                         widget.kind == WidgetKind::Page ||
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
