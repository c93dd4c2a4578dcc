#include "widgets/list_view.h"

#include "widgets/bindings.h"
#include "widgets/events.h"
#include "widgets/layout.h"
#include "widgets/scrolling.h"
#include "widgets/ui_tree.h"
#include "widgets/widget_states.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

void visitSubtree(Widget& widget, const auto& visit) {
    visit(widget);
    for (const auto& child : widget.children) visitSubtree(*child, visit);
}

bool holds(const Widget& root, const Widget* widget) {
    if (!widget) return false;
    if (&root == widget) return true;
    return std::any_of(root.children.begin(), root.children.end(),
                       [&](const std::unique_ptr<Widget>& child) { return holds(*child, widget); });
}

// A layout's passes at most: each measures the rows it took, which moves the window at most once more for rows
// whose heights differ from the estimate; the last pass's rows are placed whatever it measured.
constexpr int kMeasurePasses = 4;

}  // namespace

bool isListView(const Widget& widget) { return widget.kind == WidgetKind::ListView; }

ListView::ListView(UiTree& tree, const ListViewDeclaration& declaration, Widget& view)
    : tree_(tree), declaration_(declaration), list_(tree.behaviour.model->findList(declaration.list)), view_(&view) {
    resetRows();
    observer_ = list_->observe([this](const ListChange& change) { follow(change); });
}

ListView::~ListView() {
    list_->unobserve(observer_);
    const auto unobserve = [&](const RowInstance& instance) {
        for (DataModel::ObserverId id : instance.observers) tree_.behaviour.model->unobserve(id);
    };
    for (const LiveRow& row : live_) unobserve(row.instance);
    for (const SpareRow& row : spare_) unobserve(row.instance);
}

void ListView::resetRows() {
    recycleLive(0, static_cast<std::size_t>(-1));
    extentsRowHeight_ = view_->rowHeight;
    extentsSpacing_ = view_->spacing;
    extents_.reset(list_->size(), extentsRowHeight_, extentsSpacing_);
}

void ListView::showSelected(const RowInstance& instance, bool on) {
    visitSubtree(*instance.root, [&](Widget& widget) {
        if (tree_.behaviour.widgets.contains(widget.key)) setInteractionState(tree_, widget, InteractionState::Selected, on);
    });
}

// Live rows with index in [first, end) go to the spare rows, their widgets out of the view, any input on them
// forgotten.
void ListView::recycleLive(std::size_t first, std::size_t end) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < live_.size(); ++i) {
        LiveRow& row = live_[i];
        std::unique_ptr<Widget>& root = view_->children[i];
        if (row.index < first || row.index >= end) {
            if (kept != i) {
                live_[kept] = std::move(row);
                view_->children[kept] = std::move(root);
            }
            ++kept;
            continue;
        }
        forgetInputIn(tree_.input, *root);
        if (selected_ == row.index) showSelected(row.instance, false);
        spare_.push_back({std::move(row.instance), std::move(root)});
    }
    live_.resize(kept);
    view_->children.resize(kept);
}

void ListView::shiftIndices(std::size_t from, std::ptrdiff_t by) {
    const RowTemplate& tmpl = *declaration_.row;
    for (LiveRow& row : live_) {
        if (row.index < from) continue;
        row.index = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(row.index) + by);
        if (tmpl.showsIndex) bindRow(tree_, tmpl, row.instance, *list_, row.index, std::nullopt, false, counts_);
    }
}

// The rows [first, last] as widgets, in order: the live ones kept, the others from spare rows rebound to them or,
// when there are none, built; rows outside go spare, and spare rows beyond as many as are live are released.
void ListView::takeRows(std::size_t first, std::size_t last) {
    const std::size_t wanted = last >= first ? last - first + 1 : 0;
    if (live_.size() == wanted && (wanted == 0 || (live_.front().index == first && live_.back().index == last))) return;
    recycleLive(0, first);
    recycleLive(last + 1, static_cast<std::size_t>(-1));
    const RowTemplate& tmpl = *declaration_.row;
    nextLive_.clear();
    owned_.clear();
    std::size_t kept = 0;
    for (std::size_t index = first; index <= last && wanted > 0; ++index) {
        if (kept < live_.size() && live_[kept].index == index) {
            nextLive_.push_back(std::move(live_[kept]));
            owned_.push_back(std::move(view_->children[kept]));
            ++kept;
            continue;
        }
        LiveRow& row = nextLive_.emplace_back();
        row.index = index;
        if (!spare_.empty()) {
            row.instance = std::move(spare_.back().instance);
            owned_.push_back(std::move(spare_.back().root));
            spare_.pop_back();
            bindRow(tree_, tmpl, row.instance, *list_, index, std::nullopt, false, counts_);
        } else {
            owned_.push_back(instantiateRow(tree_, tmpl, *list_, index, row.instance, counts_));
        }
        if (selected_ == index) showSelected(row.instance, true);
    }
    std::swap(live_, nextLive_);
    view_->children.clear();
    for (std::unique_ptr<Widget>& root : owned_) view_->children.push_back(std::move(root));
    while (spare_.size() > live_.size()) {
        releaseRow(tree_, tmpl, spare_.back().instance, counts_);
        spare_.pop_back();
    }
}

// The rows above `anchor` changed their extent: the position follows, so that what is on screen stays (and a drag
// in progress goes on from there).
void ListView::keepAnchored(double topBefore, std::size_t anchor) {
    const float moved = static_cast<float>(extents_.top(anchor) - topBefore);
    if (moved == 0.0f) return;
    view_->scroll.y.position += moved;
    if (tree_.input.scrollDrag.view == view_) tree_.input.scrollDrag.startY += moved;
}

void ListView::settleSelection() {
    const float index = view_->selectedIndex;
    const std::optional<std::size_t> wanted =
        index >= 0.0f && index < static_cast<float>(list_->size()) ? std::optional(static_cast<std::size_t>(index))
                                                                     : std::nullopt;
    if (wanted == selected_) return;
    for (const LiveRow& row : live_) {
        if (row.index == selected_) showSelected(row.instance, false);
        if (row.index == wanted) showSelected(row.instance, true);
    }
    selected_ = wanted;
}

void ListView::layOutRows() {
    Widget& view = *view_;
    if (view.rowHeight != extentsRowHeight_ || view.spacing != extentsSpacing_) resetRows();
    settleSelection();
    const Rect inner{view.frame.x + view.padding, view.frame.y + view.padding,
                     std::max(view.frame.width - 2.0f * view.padding, 0.0f),
                     std::max(view.frame.height - 2.0f * view.padding, 0.0f)};
    ScrollAxis& axis = view.scroll.y;
    const auto settleRange = [&] {
        axis.viewport = inner.height;
        axis.range = std::max(static_cast<float>(extents_.extent()) - inner.height, 0.0f);
        if (axis.motion == AxisMotion::Still) axis.position = axis.offset();
    };
    view.scroll.x.viewport = inner.width;
    view.scroll.x.range = 0.0f;
    settleRange();
    for (int pass = 0; pass < kMeasurePasses; ++pass) {
        if (extents_.size() == 0) {
            takeRows(1, 0);
            break;
        }
        const float shown = std::round(axis.position);
        takeRows(extents_.rowAt(std::max(shown - kListViewMargin, 0.0f)),
                 extents_.rowAt(std::max(shown + inner.height + kListViewMargin, 0.0f)));
        if (extents_.fixed()) break;
        const std::size_t anchor = extents_.rowAt(std::max(axis.position, 0.0f));
        const double anchorTop = extents_.top(anchor);
        bool changed = false;
        // At the width each row is placed at, so that wrapping labels in it break their lines as laid out.
        for (const LiveRow& row : live_) {
            changed = extents_.measure(row.index, measure(*row.instance.root, *tree_.text, inner.width).height) || changed;
        }
        if (!changed) break;
        keepAnchored(anchorTop, anchor);
        settleRange();
    }
    const float shown = std::round(axis.position);
    view.scroll.shown = {0.0f, shown};
    for (const LiveRow& row : live_) {
        const float top = inner.y - shown + static_cast<float>(extents_.top(row.index));
        layoutAt(*row.instance.root, {inner.x, top, inner.width, extents_.height(row.index)}, *tree_.text);
    }
}

void ListView::follow(const ListChange& change) {
    ScrollAxis& axis = view_->scroll.y;
    const std::size_t anchor = extents_.size() ? extents_.rowAt(std::max(axis.position, 0.0f)) : 0;
    const double anchorTop = extents_.size() ? extents_.top(anchor) : 0.0;
    std::optional<std::size_t> selected = selected_;
    switch (change.kind) {
        case ListChange::Kind::Inserted:
            extents_.insert(change.row, change.count);
            shiftIndices(change.row, static_cast<std::ptrdiff_t>(change.count));
            if (selected && *selected >= change.row) *selected += change.count;
            if (change.row < anchor) keepAnchored(anchorTop, anchor + change.count);
            break;
        case ListChange::Kind::Removed: {
            const std::size_t end = change.row + change.count;
            recycleLive(change.row, end);
            extents_.remove(change.row, change.count);
            shiftIndices(end, -static_cast<std::ptrdiff_t>(change.count));
            if (selected && *selected >= end) *selected -= change.count;
            else if (selected && *selected >= change.row) selected.reset();
            if (end <= anchor) keepAnchored(anchorTop, anchor - change.count);
            break;
        }
        case ListChange::Kind::Moved: {
            const std::size_t from = change.row, to = change.to;
            recycleLive(from, from + 1);  // the rows between keep their order; the moved one is taken again
            extents_.move(from, to);
            const auto moved = [&](std::size_t index) {
                if (index == from) return to;
                if (from < to && index > from && index <= to) return index - 1;
                if (to < from && index >= to && index < from) return index + 1;
                return index;
            };
            const RowTemplate& tmpl = *declaration_.row;
            for (LiveRow& row : live_) {
                const std::size_t index = moved(row.index);
                if (index == row.index) continue;
                row.index = index;
                if (tmpl.showsIndex) bindRow(tree_, tmpl, row.instance, *list_, index, std::nullopt, false, counts_);
            }
            if (selected) selected = moved(*selected);
            break;
        }
        case ListChange::Kind::Changed: {
            const auto built = std::find_if(live_.begin(), live_.end(),
                                            [&](const LiveRow& row) { return row.index == change.row; });
            if (built != live_.end()) {
                bindRow(tree_, *declaration_.row, built->instance, *list_, built->index, change.field, true, counts_);
            } else {
                extents_.forget(change.row);  // its height may be another now; measured again when it is built
            }
            break;
        }
        case ListChange::Kind::Reset:
            resetRows();
            selected.reset();
            break;
    }
    if (selected != selected_) {
        // The selected row is the same row, at its new place: no on-select, which is the user's.
        selected_ = selected;  // its widgets, if live, kept their state
        view_->selectedIndex = selected ? static_cast<float>(*selected) : -1.0f;
        writeBack("selected-index", view_->selectedIndex);
    }
    if (tree_.laidOut) layOutRows();
}

void ListView::writeBack(const char* property, double value) {
    for (const Binding& binding : tree_.behaviour.bindings) {
        if (binding.widget != view_->key || !binding.twoWay || binding.property->name != property) continue;
        tree_.behaviour.model->set(binding.path, value);
    }
}

void ListView::select(std::optional<std::size_t> row) {
    if (row && *row >= list_->size()) row.reset();
    if (row == selected_) return;
    view_->selectedIndex = row ? static_cast<float>(*row) : -1.0f;
    settleSelection();
    writeBack("selected-index", view_->selectedIndex);
    dispatch(tree_, *view_, "select");
}

void ListView::scrollRowIntoView(std::size_t row) {
    if (row >= extents_.size()) return;
    const ScrollAxis& axis = view_->scroll.y;
    const float top = static_cast<float>(extents_.top(row));
    const float bottom = top + extents_.height(row);
    const float at = axis.offset();
    float wanted = at;
    if (top < at) wanted = top;
    else if (bottom > at + axis.viewport) wanted = std::min(top, bottom - axis.viewport);
    if (wanted != at) scrollTo(tree_, *view_, 0.0f, wanted);
}

std::size_t ListView::rowsPerPage() const {
    const float page = std::max(view_->scroll.y.viewport, 1.0f);
    return std::max<std::size_t>(1, static_cast<std::size_t>(page / (extents_.estimate() + view_->spacing)));
}

bool ListView::handleKey(NavigationKey key) {
    const std::size_t rows = list_->size();
    if (rows == 0) return false;
    const std::size_t shown = extents_.rowAt(std::max(view_->scroll.y.offset(), 0.0f));
    const std::size_t page = rowsPerPage();
    std::size_t target = 0;
    switch (key) {
        case NavigationKey::Up: target = selected_ ? (*selected_ > 0 ? *selected_ - 1 : 0) : shown; break;
        case NavigationKey::Down: target = selected_ ? std::min(*selected_ + 1, rows - 1) : shown; break;
        case NavigationKey::PageUp: target = selected_ ? *selected_ - std::min(*selected_, page) : shown; break;
        case NavigationKey::PageDown: target = selected_ ? std::min(*selected_ + page, rows - 1) : shown; break;
        case NavigationKey::Home: target = 0; break;
        case NavigationKey::End: target = rows - 1; break;
        default: return false;
    }
    select(target);
    scrollRowIntoView(target);
    return true;
}

std::optional<std::size_t> ListView::rowAt(float x, float y) const {
    if (!view_->frame.contains(x, y)) return std::nullopt;
    for (const LiveRow& row : live_) {
        if (row.instance.root->frame.contains(x, y)) return row.index;
    }
    return std::nullopt;
}

void startListViews(UiTree& tree) {
    for (const ListViewDeclaration& declaration : tree.listViewDeclarations) {
        Widget* view = tree.widgets.find(declaration.view);
        tree.listViews.push_back(std::make_unique<ListView>(tree, declaration, *view));
    }
}

void layOutListViews(UiTree& tree) {
    for (const std::unique_ptr<ListView>& list : tree.listViews) {
        if (list->view().visible) list->layOutRows();
    }
}

ListView* listViewHolding(UiTree& tree, const Widget* widget) {
    for (const std::unique_ptr<ListView>& list : tree.listViews) {
        if (holds(list->view(), widget)) return list.get();
    }
    return nullptr;
}

ListView* listViewOf(UiTree& tree, const Widget& view) {
    for (const std::unique_ptr<ListView>& list : tree.listViews) {
        if (&list->view() == &view) return list.get();
    }
    return nullptr;
}

}  // namespace glint
