#include "widgets/repeat.h"

#include "widgets/ui_tree.h"

#include <algorithm>

namespace glint {
namespace {

void visitSubtree(Widget& widget, const auto& visit) {
    visit(widget);
    for (const auto& child : widget.children) visitSubtree(*child, visit);
}

bool contains(const Widget& root, const Widget* widget) {
    if (!widget) return false;
    if (&root == widget) return true;
    return std::any_of(root.children.begin(), root.children.end(),
                       [&](const std::unique_ptr<Widget>& child) { return contains(*child, widget); });
}

}  // namespace

bool ItemBinding::reads(std::size_t field) const {
    return std::find(inputs.begin(), inputs.end(), std::optional<std::size_t>(field)) != inputs.end();
}

bool ItemBinding::readsIndex() const {
    return std::find(inputs.begin(), inputs.end(), std::nullopt) != inputs.end();
}

namespace {

// The binding's value for row `row`.
DataValue evaluateForRow(const ItemBinding& binding, const DataList& list, std::size_t row) {
    const DataValue index = static_cast<double>(row);
    std::vector<const DataValue*> inputs;
    inputs.reserve(binding.inputs.size());
    for (const std::optional<std::size_t>& field : binding.inputs) inputs.push_back(field ? &list.value(row, *field) : &index);
    return evaluate(*binding.value, inputs);
}

void showRowValue(UiTree& tree, const RowTemplate& tmpl, const RowInstance& instance, const ItemBinding& binding,
                  const DataList& list, std::size_t row, bool animate, RowCounts& counts) {
    const WidgetKey key = instance.keyOf(tmpl, binding.widget);
    Widget* widget = tree.widgets.find(key);
    if (binding.animation) {
        const auto behaviour = tree.behaviour.widgets.find(key);
        if (!widget || behaviour == tree.behaviour.widgets.end()) return;
        const bool on = std::get<bool>(evaluateForRow(binding, list, row));
        setAnimationRunning(behaviour->second.animations.at(*binding.animation), *widget, on);
        ++counts.propertiesSet;
        return;
    }
    const std::optional<PropertyValue> shown = toPropertyValue(*binding.property, evaluateForRow(binding, list, row));
    if (!widget || !shown) return;
    setBaseProperty(tree, *widget, *binding.property, *shown, animate);
    ++counts.propertiesSet;
}

}  // namespace

void forgetInputIn(InputState& input, const Widget& root) {
    for (Widget** held : {&input.hovered, &input.pressed, &input.focused}) {
        if (contains(root, *held)) *held = nullptr;
    }
    if (!input.pressed) input.dragging = false;
    if (contains(root, input.scrollDrag.view)) input.scrollDrag = ScrollDrag{};
}

WidgetKey RowInstance::keyOf(const RowTemplate& tmpl, WidgetKey templateKey) const {
    return firstKey + (templateKey - tmpl.firstKey);
}

std::unique_ptr<Widget> instantiateRow(UiTree& tree, const RowTemplate& tmpl, const DataList& list, std::size_t row,
                                       RowInstance& out, RowCounts& counts) {
    auto root = std::make_unique<Widget>(*tmpl.prototype);
    out.root = root.get();
    out.firstKey = tree.widgets.claimKeys(tmpl.keyCount);
    visitSubtree(*root, [&](Widget& widget) {
        widget.key = out.keyOf(tmpl, widget.key);
        ++counts.widgetsBuilt;
    });
    tree.widgets.add(*root);
    UiBehaviour& behaviour = tree.behaviour;
    for (const auto& [key, widgetBehaviour] : tmpl.behaviours) behaviour.widgets[out.keyOf(tmpl, key)] = widgetBehaviour;
    visitSubtree(*root, [&](Widget& widget) { settleBehaviour(tree, widget); });

    std::vector<Binding> bindings = tmpl.dataBindings;
    for (Binding& binding : bindings) binding.widget = out.keyOf(tmpl, binding.widget);
    behaviour.bindings.insert(behaviour.bindings.end(), bindings.begin(), bindings.end());  // for two-way edits
    const BindingContext context(*behaviour.model, bindings, tree.widgets, tree, tree);
    out.observers = followBindings(context);
    const std::vector<DataModel::ObserverId> switches =
        followAnimationSwitches(context, out.firstKey, out.firstKey + static_cast<WidgetKey>(tmpl.keyCount));
    out.observers.insert(out.observers.end(), switches.begin(), switches.end());
    bindRow(tree, tmpl, out, list, row, std::nullopt, false, counts);
    for (const RepeatDeclaration& nested : tmpl.repeats) {
        Widget* container = tree.widgets.find(out.keyOf(tmpl, nested.parent));
        out.repeats.push_back(std::make_unique<Repeater>(tree, nested, *container, out.repeats));
    }
    return root;
}

void bindRow(UiTree& tree, const RowTemplate& tmpl, RowInstance& instance, const DataList& list, std::size_t row,
             std::optional<std::size_t> field, bool animate, RowCounts& counts) {
    for (const ItemBinding& binding : tmpl.itemBindings) {
        if (!field || binding.reads(*field)) showRowValue(tree, tmpl, instance, binding, list, row, animate, counts);
    }
}

void releaseRow(UiTree& tree, const RowTemplate& tmpl, RowInstance& instance, RowCounts& counts) {
    for (const std::unique_ptr<Repeater>& nested : instance.repeats) nested->releaseAll();
    instance.repeats.clear();
    UiBehaviour& behaviour = tree.behaviour;
    for (DataModel::ObserverId id : instance.observers) behaviour.model->unobserve(id);
    instance.observers.clear();
    const WidgetKey first = instance.firstKey;
    const WidgetKey end = first + static_cast<WidgetKey>(tmpl.keyCount);
    std::erase_if(behaviour.bindings, [&](const Binding& b) { return b.widget >= first && b.widget < end; });
    for (WidgetKey key = first; key < end; ++key) behaviour.widgets.erase(key);
    forgetInputIn(tree.input, *instance.root);
    visitSubtree(*instance.root, [&](Widget&) { ++counts.widgetsReleased; });
    tree.widgets.remove(*instance.root);
}

Repeater::Repeater(UiTree& tree, const RepeatDeclaration& declaration, Widget& container,
                   std::span<const std::unique_ptr<Repeater>> earlier)
    : tree_(tree), declaration_(declaration), list_(tree.behaviour.model->findList(declaration.list)),
      container_(&container) {
    for (const std::unique_ptr<Repeater>& other : earlier) {
        if (other->container_ == container_) before_.push_back(other.get());
    }
    insertRows(0, list_->size());
    observer_ = list_->observe([this](const ListChange& change) { follow(change); });
}

Repeater::~Repeater() {
    list_->unobserve(observer_);
    for (const RowInstance& row : rows_) {
        for (DataModel::ObserverId id : row.observers) tree_.behaviour.model->unobserve(id);
    }
}

void Repeater::releaseAll() { removeRows(0, rows_.size()); }

std::size_t Repeater::firstChild() const {
    std::size_t first = declaration_.position;
    for (const Repeater* other : before_) first += other->rows();
    return first;
}

void Repeater::follow(const ListChange& change) {
    switch (change.kind) {
        case ListChange::Kind::Inserted: insertRows(change.row, change.count); break;
        case ListChange::Kind::Removed: removeRows(change.row, change.count); break;
        case ListChange::Kind::Moved: moveRow(change.row, change.to); break;
        case ListChange::Kind::Changed:
            bindRow(tree_, *declaration_.row, rows_[change.row], *list_, change.row, change.field, true, counts_);
            break;
        case ListChange::Kind::Reset:
            removeRows(0, rows_.size());
            insertRows(0, list_->size());
            break;
    }
}

void Repeater::insertRows(std::size_t at, std::size_t count) {
    if (count == 0) return;
    std::vector<std::unique_ptr<Widget>> widgets;
    std::vector<RowInstance> made(count);
    widgets.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        widgets.push_back(instantiateRow(tree_, *declaration_.row, *list_, at + i, made[i], counts_));
    }
    const auto place = container_->children.begin() + static_cast<std::ptrdiff_t>(firstChild() + at);
    container_->children.insert(place, std::make_move_iterator(widgets.begin()), std::make_move_iterator(widgets.end()));
    rows_.insert(rows_.begin() + static_cast<std::ptrdiff_t>(at), std::make_move_iterator(made.begin()),
                 std::make_move_iterator(made.end()));
    renumber(at + count, rows_.size());
}

void Repeater::removeRows(std::size_t at, std::size_t count) {
    if (count == 0) return;
    for (std::size_t i = at; i < at + count; ++i) releaseRow(tree_, *declaration_.row, rows_[i], counts_);
    const auto first = container_->children.begin() + static_cast<std::ptrdiff_t>(firstChild() + at);
    container_->children.erase(first, first + static_cast<std::ptrdiff_t>(count));
    rows_.erase(rows_.begin() + static_cast<std::ptrdiff_t>(at), rows_.begin() + static_cast<std::ptrdiff_t>(at + count));
    renumber(at, rows_.size());
}

void Repeater::moveRow(std::size_t from, std::size_t to) {
    const auto rotate = [&](auto begin) {
        if (from < to) {
            std::rotate(begin + from, begin + from + 1, begin + to + 1);
        } else {
            std::rotate(begin + to, begin + from, begin + from + 1);
        }
    };
    rotate(container_->children.begin() + static_cast<std::ptrdiff_t>(firstChild()));
    rotate(rows_.begin());
    renumber(std::min(from, to), std::max(from, to) + 1);
}

void Repeater::renumber(std::size_t first, std::size_t last) {
    if (!declaration_.row->showsIndex) return;
    const RowTemplate& tmpl = *declaration_.row;
    for (std::size_t row = first; row < last; ++row) {
        for (const ItemBinding& binding : tmpl.itemBindings) {
            if (binding.readsIndex()) showRowValue(tree_, tmpl, rows_[row], binding, *list_, row, false, counts_);
        }
    }
}

void startRepeaters(UiTree& tree) {
    for (const RepeatDeclaration& declaration : tree.repeats) {
        Widget* container = tree.widgets.find(declaration.parent);
        tree.repeaters.push_back(std::make_unique<Repeater>(tree, declaration, *container, tree.repeaters));
    }
}

}  // namespace glint
