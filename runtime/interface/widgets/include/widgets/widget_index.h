#pragma once
// The widget lookup: every widget of a tree by its key (Widget::key).
#include "widgets/widget.h"

#include <vector>

namespace glint {

class WidgetIndex {
public:
    WidgetIndex() = default;
    // Every widget under `root`, `root` included. The widgets must stay where they are while the index is used.
    explicit WidgetIndex(Widget& root);

    // The widget with `key`, or none.
    Widget* find(WidgetKey key) const;

private:
    void add(Widget& widget);

    std::vector<Widget*> byKey_;
};

}  // namespace glint
