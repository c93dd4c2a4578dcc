#include "widgets/widget_index.h"

namespace glint {

WidgetIndex::WidgetIndex(Widget& root) { add(root); }

void WidgetIndex::add(Widget& widget) {
    if (widget.key >= byKey_.size()) byKey_.resize(widget.key + 1, nullptr);
    byKey_[widget.key] = &widget;
    for (auto& child : widget.children) add(*child);
}

Widget* WidgetIndex::find(WidgetKey key) const { return key < byKey_.size() ? byKey_[key] : nullptr; }

}  // namespace glint
