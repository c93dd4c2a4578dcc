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

    // Every widget under `widget`, `widget` included, by the key it has; and no more.
    void add(Widget& widget);
    void remove(const Widget& widget);
    // Keys up to `last` are taken, by widgets in the index or not (a <repeat>'s template, which is in no tree).
    void reserveKeys(WidgetKey last);
    // `count` keys no widget has had, in a row: the first of them.
    WidgetKey claimKeys(std::size_t count);

private:

    std::vector<Widget*> byKey_;
};

}  // namespace glint
