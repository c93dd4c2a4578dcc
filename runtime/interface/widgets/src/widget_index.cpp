#include "widgets/widget_index.h"

namespace glint {

WidgetIndex::WidgetIndex(Widget& root) { add(root); }

void WidgetIndex::add(Widget& widget) {
    if (widget.key >= byKey_.size()) byKey_.resize(widget.key + 1, nullptr);
    byKey_[widget.key] = &widget;
    for (auto& child : widget.children) add(*child);
}

void WidgetIndex::remove(const Widget& widget) {
    if (widget.key < byKey_.size() && byKey_[widget.key] == &widget) byKey_[widget.key] = nullptr;
    for (const auto& child : widget.children) remove(*child);
}

void WidgetIndex::reserveKeys(WidgetKey last) {
    if (last >= byKey_.size()) byKey_.resize(static_cast<std::size_t>(last) + 1, nullptr);
}

WidgetKey WidgetIndex::claimKeys(std::size_t count) {
    const auto first = static_cast<WidgetKey>(byKey_.size());
    byKey_.resize(byKey_.size() + count, nullptr);
    return first;
}

Widget* WidgetIndex::find(WidgetKey key) const { return key < byKey_.size() ? byKey_[key] : nullptr; }

}  // namespace glint
