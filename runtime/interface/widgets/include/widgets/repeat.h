#pragma once
// <repeat model="{library.tracks}">: a template of widgets instantiated once per row of a data list, in the
// container that holds the <repeat>, following the list's edits row by row. The template is compiled once by
// markup (RowTemplate); this file makes and remakes rows from it at run time:
//   instantiateRow  builds the widgets of one row: a copy of the template, fresh keys, its bindings connected;
//   bindRow         shows another row in widgets already built (what a recycling list view does);
//   releaseRow      lets go of a row's widgets (keys, bindings, states, input) before they are destroyed.
// A Repeater is one live <repeat>: it keeps a RowInstance per row and calls these three on each ListChange, so
// an edit touches only the rows it names (and, for a template that shows {item.index}, the index of the rows
// after them).
#include "widgets/bindings.h"
#include "widgets/data_list.h"
#include "widgets/expression.h"
#include "widgets/input.h"
#include "widgets/widget.h"
#include "widgets/widget_states.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace glint {

struct UiTree;
struct RowTemplate;

// A property bound to the row: a value (widgets/expression.h) whose inputs are all the row's: for each input,
// the field it reads, or none for item.index, the row's number from 0. With `animation`, the value is the
// boolean `running` of that animation of the widget (its index in the behaviour's animations), not a property:
// each row's animation runs while its own item says so.
struct ItemBinding {
    WidgetKey widget = 0;
    const PropertyDescriptor* property = nullptr;
    std::optional<std::size_t> animation;
    std::shared_ptr<const Expression> value;
    std::vector<std::optional<std::size_t>> inputs;
    bool reads(std::size_t field) const;
    bool readsIndex() const;
};

// A <repeat> as markup declares it: the list it follows, and where its rows go: the container `parent`, after
// `position` of that container's own children (and the rows of the container's earlier repeats).
struct RepeatDeclaration {
    std::string list;
    WidgetKey parent = 0;
    std::size_t position = 0;
    std::shared_ptr<const RowTemplate> row;
};

// The template child of a <repeat>, built once as a widget subtree that is in no tree. Its keys, and the keys its
// bindings, behaviours and nested repeats name, are [firstKey, firstKey + keyCount), given in build order as
// every widget's are; a row's copy of it takes keys of its own at the same offsets.
struct RowTemplate {
    std::unique_ptr<Widget> prototype;
    WidgetKey firstKey = 0;
    std::size_t keyCount = 0;
    std::vector<ItemBinding> itemBindings;
    std::vector<Binding> dataBindings;  // {player.volume} inside the template: each row follows the model too
    WidgetBehaviours behaviours;        // states and transitions, before any widget settles them
    std::vector<RepeatDeclaration> repeats;  // <repeat>s inside the template, one per row of this one
    bool showsIndex = false;                 // some item binding reads item.index
};

class Repeater;

// The widgets of one row, placed in their container by the caller.
struct RowInstance {
    Widget* root = nullptr;
    WidgetKey firstKey = 0;  // its keys: firstKey + (template key - template's firstKey)
    std::vector<DataModel::ObserverId> observers;    // its data bindings' subscriptions
    std::vector<std::unique_ptr<Repeater>> repeats;  // its nested repeats
    WidgetKey keyOf(const RowTemplate& tmpl, WidgetKey templateKey) const;
};

// What instantiating and binding rows did, summed over a repeater's life: the widgets built and released, and
// the properties set from a row (each item binding applied once counts one).
struct RowCounts {
    std::size_t widgetsBuilt = 0;
    std::size_t widgetsReleased = 0;
    std::size_t propertiesSet = 0;
};

// Builds row `row` of `list` from `tmpl`: the widgets (returned in `out`, not yet placed), registered in the
// tree's widget index under fresh keys, their states settled, their data bindings following the model and their
// item bindings showing the row; nested repeats fill their containers.
std::unique_ptr<Widget> instantiateRow(UiTree& tree, const RowTemplate& tmpl, const DataList& list, std::size_t row,
                                       RowInstance& out, RowCounts& counts);
// Shows row `row` of `list` in `instance`, built from `tmpl`; `field`, when given, applies only the bindings of
// that field (a ListChange::Changed). Animates as a data binding does when `animate`.
void bindRow(UiTree& tree, const RowTemplate& tmpl, RowInstance& instance, const DataList& list, std::size_t row,
             std::optional<std::size_t> field, bool animate, RowCounts& counts);
// Forgets `instance` before its widgets are destroyed: its keys, data bindings, behaviours and any hover, press
// or focus on them; its nested repeats stop following their lists.
void releaseRow(UiTree& tree, const RowTemplate& tmpl, RowInstance& instance, RowCounts& counts);

// Lets go of any hover, press, focus or scroll drag on `root` or a widget under it: what input holds are raw
// pointers, which a row's widgets released or recycled for another row must not be left behind in.
void forgetInputIn(InputState& input, const Widget& root);

class Repeater {
public:
    // Fills `container` with a row per row of `declaration.list` and follows the list from then on. `earlier`:
    // the repeaters already started beside this one (the same container's come before its rows).
    Repeater(UiTree& tree, const RepeatDeclaration& declaration, Widget& container,
             std::span<const std::unique_ptr<Repeater>> earlier);
    // Stops following the list and the model; the widgets go with the tree.
    ~Repeater();
    // Releases every row (releaseRow) and takes the rows' widgets out of the container.
    void releaseAll();
    Repeater(const Repeater&) = delete;
    Repeater& operator=(const Repeater&) = delete;

    std::size_t rows() const { return rows_.size(); }
    const RowCounts& counts() const { return counts_; }
    Widget& container() const { return *container_; }

private:
    void follow(const ListChange& change);
    void insertRows(std::size_t at, std::size_t count);
    void removeRows(std::size_t at, std::size_t count);
    void moveRow(std::size_t from, std::size_t to);
    void renumber(std::size_t first, std::size_t last);  // re-applies {item.index} of rows [first, last)
    // Where row 0's widget is in the container's children: after the repeat's own position and the rows of the
    // container's repeats declared before it.
    std::size_t firstChild() const;

    UiTree& tree_;
    const RepeatDeclaration& declaration_;
    DataList* list_;
    Widget* container_;
    std::vector<const Repeater*> before_;  // the same container's earlier repeaters
    std::vector<RowInstance> rows_;
    RowCounts counts_;
    DataList::ObserverId observer_ = 0;
};

// Starts every <repeat> outside a template (UiTree::repeats), in declaration order.
void startRepeaters(UiTree& tree);

}  // namespace glint
