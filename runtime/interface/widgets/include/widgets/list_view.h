#pragma once
// <list-view model="{library.tracks}">: a vertical scroll view over a data list that holds widgets only for the
// rows that meet its viewport, or lie within kListViewMargin of it; a list of 100,000 rows has as many widgets
// as one of 100. A row that scrolls out is recycled: its widgets show the row that scrolls in (bindRow,
// widgets/repeat.h), so scrolling builds nothing once the view is full. Where rows lie comes from RowExtents
// (row_extents.h): a fixed row-height, or each row's height measured as it is laid out, with an estimate for the
// rows not seen yet; when a measurement corrects the estimate, the scroll position moves by what changed above
// the first row shown, so the rows on screen stay where they are. A list edit rebuilds, rebinds or recycles only
// the rows it names that are in view.
// Selection: selected-index (two-way), the Selected state on every widget of the selected row, on-select; a click
// on a row selects it, and Up/Down, Page Up/Down, Home and End move the selection and scroll it into view.
#include <glint/Input.h>

#include "widgets/data_list.h"
#include "widgets/repeat.h"
#include "widgets/row_extents.h"
#include "widgets/widget.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct UiTree;

// How far beyond the viewport's top and bottom rows still exist as widgets (pixels): a wheel step or a frame of
// a flick shows rows already built.
inline constexpr float kListViewMargin = 256.0f;

// A <list-view> as markup declares it: the widget, the list it shows and the template of its rows.
struct ListViewDeclaration {
    std::string list;
    WidgetKey view = 0;
    std::shared_ptr<const RowTemplate> row;
};

bool isListView(const Widget& widget);

class ListView {
public:
    ListView(UiTree& tree, const ListViewDeclaration& declaration, Widget& view);
    ~ListView();
    ListView(const ListView&) = delete;
    ListView& operator=(const ListView&) = delete;

    // Takes the rows the viewport needs (building, recycling and measuring them) and places them; the scroll
    // position follows a corrected estimate.
    void layOutRows();
    // Selects `row` (none: nothing) as the user did: the Selected states, selected-index and its binding, on-select.
    void select(std::optional<std::size_t> row);
    // Scrolls by the least that shows row `row` whole.
    void scrollRowIntoView(std::size_t row);
    // Up/Down, Page Up/Down, Home and End; false for another key.
    bool handleKey(NavigationKey key);
    // The row at (x, y) in the view's frame, if one is built there.
    std::optional<std::size_t> rowAt(float x, float y) const;

    Widget& view() const { return *view_; }
    const RowExtents& extents() const { return extents_; }
    std::optional<std::size_t> selected() const { return selected_; }
    // The rows built as widgets now, spare ones included, and what building and binding them did so far.
    std::size_t rowsBuilt() const { return live_.size() + spare_.size(); }
    const RowCounts& counts() const { return counts_; }

private:
    struct LiveRow {
        std::size_t index = 0;
        RowInstance instance;
    };
    struct SpareRow {
        RowInstance instance;
        std::unique_ptr<Widget> root;
    };

    void follow(const ListChange& change);
    void resetRows();
    void shiftIndices(std::size_t from, std::ptrdiff_t by);
    void recycleLive(std::size_t first, std::size_t end);  // the live rows with index in [first, end)
    void keepAnchored(double topBefore, std::size_t anchor);
    void takeRows(std::size_t first, std::size_t last);
    void showSelected(const RowInstance& instance, bool on);
    void settleSelection();
    std::size_t rowsPerPage() const;
    void writeBack(const char* property, double value);

    UiTree& tree_;
    const ListViewDeclaration& declaration_;
    DataList* list_;
    Widget* view_;
    RowExtents extents_;
    float extentsRowHeight_ = 0.0f;  // the row-height and spacing the extents were made for
    float extentsSpacing_ = 0.0f;
    std::vector<LiveRow> live_;  // by index, each root the view's child at the same place
    std::vector<SpareRow> spare_;
    // Reused each layout, so that scrolling through built rows allocates nothing.
    std::vector<LiveRow> nextLive_;
    std::vector<std::unique_ptr<Widget>> owned_;
    std::optional<std::size_t> selected_;
    RowCounts counts_;
    DataList::ObserverId observer_ = 0;
};

// Starts a ListView per UiTree::listViewDeclarations.
void startListViews(UiTree& tree);
// Lays out the rows of every list view shown (Ui's layout calls it after the tree's).
void layOutListViews(UiTree& tree);
// The list view that is or holds `widget`, innermost; none when there is none.
ListView* listViewHolding(UiTree& tree, const Widget* widget);
ListView* listViewOf(UiTree& tree, const Widget& view);

}  // namespace glint
