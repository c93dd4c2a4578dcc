// <list-view> on a loaded UI: only the rows near the viewport exist as widgets, however long the list; rows
// scrolled out are recycled for the rows scrolled in, showing those rows' values; measured heights correct the
// estimate without moving what is on screen; a list edit touches only the rows in view; selection by keys and
// clicks, two-way selected-index, the selected state and on-select; input on a recycled row is let go of.
#include <glint/ListModel.h>
#include <glint/Ui.h>

#include "markup/ui_internals.h"
#include "markup_loading.h"
#include "widgets/frame_description.h"
#include "widgets/list_view.h"
#include "widgets/ui_tree.h"
#include "widgets/widget_states.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace glint {
namespace {

// A 300-pixel viewport over rows 40 pixels tall, 10 apart (50 a row): 6 rows in view, and the margin of 256
// pixels above and below holds 5.12 rows more each way.
std::string markup(const std::string& rowHeight = "40", const std::string& rowWidgets = "") {
    return R"(<ui width="320" height="340">
  <data>
    <value name="library.selected" type="number" default="-1"/>
    <list name="library.tracks">
      <field name="title" type="text"/>
      <field name="lines" type="number"/>
    </list>
  </data>
  <column padding="20">
    <list-view id="tracks" model="{library.tracks}" row-height=")" + rowHeight + R"(" spacing="10" width="280"
               height="300" selected-index="{library.selected}" on-select="picked">
      <column class="row" width="fill" material="chrome">
        <state name="selected" tint="#ff8000"/>
        <label class="title" text="{item.title}"><state name="selected" color="#000000"/></label>)" + rowWidgets + R"(
      </column>
    </list-view>
  </column>
</ui>)";
}

class ListViewTest : public ::testing::Test {
protected:
    void load(std::size_t rows, const std::string& rowHeight = "40", const std::string& rowWidgets = "") {
        ui = test::loadClean(markup(rowHeight, rowWidgets), "list.xml");
        ASSERT_TRUE(ui);
        std::vector<ListRow> cells;
        cells.reserve(rows);
        for (std::size_t i = 0; i < rows; ++i) cells.push_back({{"title", "Track " + std::to_string(i)}, {"lines", 1.0}});
        ASSERT_TRUE(ui->list("library.tracks").value().reset(cells));
        ui->registerHandler("picked", [this](const UiEvent& event) {
            EXPECT_EQ(event.name, "select");
            ++selections;
        });
        ui->layout({320, 340});
    }
    UiTree& tree() { return UiInternals::tree(*ui); }
    ListView& view() { return *tree().listViews.front(); }
    // The widgets under the list view, and the rows they show (by the title label's text), in order.
    std::size_t widgetsUnderView() {
        std::size_t count = 0;
        auto visit = [&](auto&& self, const Widget& w) -> void {
            ++count;
            for (const auto& child : w.children) self(self, *child);
        };
        visit(visit, view().view());
        return count - 1;
    }
    std::vector<std::string> titlesShown() {
        std::vector<std::string> titles;
        for (const auto& row : view().view().children) titles.push_back(row->children.front()->text);
        return titles;
    }
    const Widget& rowWidget(std::size_t row) {
        for (const auto& child : view().view().children) {
            if (child->children.front()->text == "Track " + std::to_string(row)) return *child;
        }
        ADD_FAILURE() << "row " << row << " is not built";
        return view().view();
    }
    bool selectedState(const Widget& widget) { return isInteractionStateOn(tree(), widget, InteractionState::Selected); }
    double modelSelected() { return std::get<double>(ui->data("library.selected").value()); }
    void wheel(float dy) {
        const UiRect frame = ui->frameOf("tracks").value();
        ui->handleWheel({frame.x + 10.0f, frame.y + 10.0f, 0.0f, dy});
    }

    std::unique_ptr<Ui> ui;
    int selections = 0;
};

TEST_F(ListViewTest, TheWidgetsAliveForAHundredThousandRowsAreThoseForAHundred) {
    load(100);
    const std::size_t forHundred = widgetsUnderView();
    const std::size_t rowsForHundred = view().rowsBuilt();
    load(100000);
    EXPECT_EQ(widgetsUnderView(), forHundred);
    EXPECT_EQ(view().rowsBuilt(), rowsForHundred);
    // Rows 0..11 meet the viewport (0..300) or the 256 pixels below it (row 11 starts at 550).
    EXPECT_EQ(rowsForHundred, 12u);
    EXPECT_EQ(forHundred, 24u) << "a column and its label per row";
    EXPECT_EQ(view().view().scroll.y.range, 100000.0f * 50.0f - 10.0f - 300.0f);
}

TEST_F(ListViewTest, RowsScrolledOutAreRecycledForTheRowsScrolledIn) {
    load(1000);
    const std::size_t built = view().counts().widgetsBuilt;
    for (int step = 0; step < 200; ++step) wheel(-37.0f);  // 7,400 pixels: rows 148.. on screen
    // Rows 142..159: the margin reaches 256 pixels above 7,400 into row 142 and 556 below it into row 159; the
    // 6 rows more than the first 12 are built once, and every row after is a recycled one.
    EXPECT_EQ(view().counts().widgetsBuilt, built + 2 * 6);
    EXPECT_EQ(view().counts().widgetsReleased, 0u);
    const std::vector<std::string> titles = titlesShown();
    ASSERT_EQ(titles.size(), 18u);
    for (std::size_t i = 0; i < titles.size(); ++i) EXPECT_EQ(titles[i], "Track " + std::to_string(142 + i));
    // Each row where its index says, shifted by the scroll position.
    const Widget& row = rowWidget(148);
    EXPECT_FLOAT_EQ(row.frame.y, 20.0f + 148.0f * 50.0f - 7400.0f);
    EXPECT_FLOAT_EQ(row.frame.height, 40.0f);
    EXPECT_FLOAT_EQ(row.frame.width, 280.0f);
}

TEST_F(ListViewTest, KeysMoveTheSelectionAndScrollItIntoView) {
    load(1000);
    ASSERT_TRUE(ui->press("tracks"));
    ui->handlePointer({PointerEvent::Type::Leave, 0.0f, 0.0f});
    EXPECT_EQ(ui->focusedId(), "tracks");
    EXPECT_TRUE(ui->handleKey(NavigationKey::Down));
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(0)) << "the first key selects the first row shown";
    EXPECT_TRUE(ui->handleKey(NavigationKey::Down));
    EXPECT_TRUE(ui->handleKey(NavigationKey::Down));
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(2));
    EXPECT_EQ(modelSelected(), 2.0);
    EXPECT_EQ(selections, 3);
    EXPECT_TRUE(selectedState(rowWidget(2)));
    EXPECT_TRUE(selectedState(*rowWidget(2).children.front())) << "every widget of the row with a state";
    EXPECT_FALSE(selectedState(rowWidget(1)));
    EXPECT_TRUE(ui->handleKey(NavigationKey::PageDown));
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(8)) << "6 rows of 50 pixels a page";
    EXPECT_FLOAT_EQ(view().view().scroll.y.offset(), 8.0f * 50.0f + 40.0f - 300.0f);
    EXPECT_TRUE(ui->handleKey(NavigationKey::End));
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(999));
    EXPECT_FLOAT_EQ(view().view().scroll.y.offset(), view().view().scroll.y.range);
    EXPECT_TRUE(selectedState(rowWidget(999)));
    EXPECT_TRUE(ui->handleKey(NavigationKey::Home));
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(0));
    EXPECT_EQ(view().view().scroll.y.offset(), 0.0f);
    EXPECT_TRUE(ui->handleKey(NavigationKey::Up));
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(0)) << "held at the first row";
    for (const auto& row : view().view().children) {
        EXPECT_EQ(selectedState(*row), row->children.front()->text == "Track 0") << row->children.front()->text;
    }
}

TEST_F(ListViewTest, AClickSelectsTheRowUnderThePointerAndTheModelSelectsToo) {
    load(1000);
    const Widget& third = rowWidget(2);
    const float x = third.frame.x + 20.0f, y = third.frame.y + 20.0f;
    ui->handlePointer({PointerEvent::Type::Move, x, y});
    ui->handlePointer({PointerEvent::Type::Press, x, y});
    ui->handlePointer({PointerEvent::Type::Release, x, y});
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(2));
    EXPECT_EQ(modelSelected(), 2.0);
    EXPECT_EQ(selections, 1);
    EXPECT_TRUE(selectedState(rowWidget(2)));
    // The model selects a row that is not built yet: it shows selected when it is.
    ASSERT_TRUE(ui->setData("library.selected", 500.0));
    ui->layout({320, 340});
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(500));
    EXPECT_FALSE(selectedState(rowWidget(2)));
    EXPECT_EQ(selections, 1) << "on-select is the user's";
    ASSERT_TRUE(ui->scroll("tracks", 0.0f, -500.0f * 50.0f));
    EXPECT_TRUE(selectedState(rowWidget(500)));
    // Scrolling writes the scroll position back, not the selection, which is two-way too.
    ui->layout({320, 340});
    EXPECT_EQ(modelSelected(), 500.0);
    EXPECT_EQ(view().selected(), std::optional<std::size_t>(500));
}

TEST_F(ListViewTest, AnInsertInTheMiddleOfAHundredThousandRowsTouchesNoRowOutOfView) {
    load(100000);
    ASSERT_TRUE(ui->scroll("tracks", 0.0f, -2000.0f));  // rows 40..46 on screen
    const RowCounts before = view().counts();
    ListModel tracks = ui->list("library.tracks").value();
    ASSERT_TRUE(tracks.insert(50000, {{"title", "New"}}));
    EXPECT_EQ(view().counts().widgetsBuilt, before.widgetsBuilt);
    EXPECT_EQ(view().counts().propertiesSet, before.propertiesSet);
    // Above the rows shown, an insert moves the position by the new row, so that the same rows stay on screen,
    // touching none.
    ASSERT_TRUE(tracks.insert(10, {{"title", "Above"}}));
    EXPECT_EQ(view().view().scroll.y.offset(), 2050.0f);
    EXPECT_EQ(view().counts().widgetsBuilt, before.widgetsBuilt);
    EXPECT_EQ(view().counts().propertiesSet, before.propertiesSet);
    EXPECT_EQ(rowWidget(40).frame.y, 20.0f) << "Track 40, now row 41, still at the top of the viewport";
    // A change of a row in view rebinds that row; of one out of view, nothing.
    ASSERT_TRUE(tracks.set(45, "title", std::string("Renamed")));
    ASSERT_TRUE(tracks.set(90000, "title", std::string("Far")));
    EXPECT_EQ(view().counts().propertiesSet, before.propertiesSet + 1);
    // Removing the rows shown recycles them for the rows that take their place.
    ASSERT_TRUE(tracks.remove(40, 10));
    EXPECT_EQ(view().counts().widgetsBuilt, before.widgetsBuilt);
    EXPECT_EQ(tracks.size(), 100000u + 2u - 10u);
}

TEST_F(ListViewTest, MeasuredRowsCorrectTheEstimateWithoutMovingTheRowsOnScreen) {
    // Rows of one, two or three 20-pixel labels beneath the title: their own heights, measured as laid out.
    load(0, "0", R"(<label text="more" visible="{item.lines >= 2}"/><label text="more" visible="{item.lines >= 3}"/>)");
    std::vector<ListRow> cells;
    for (int i = 0; i < 1000; ++i) cells.push_back({{"title", "Track " + std::to_string(i)}, {"lines", 1 + i % 3}});
    ASSERT_TRUE(ui->list("library.tracks").value().reset(cells));
    ui->layout({320, 340});
    const RowExtents& extents = view().extents();
    const float one = rowWidget(0).frame.height, two = rowWidget(1).frame.height, three = rowWidget(2).frame.height;
    EXPECT_GT(two, one);
    EXPECT_GT(three, two);
    // The first pass's estimate of 48 pixels takes rows 0..9 (to 556 pixels with the margin); with their mean
    // the window reaches row 12; with the mean of rows 0..12 it ends at row 11, row 12 staying measured.
    EXPECT_FLOAT_EQ(extents.estimate(), (5.0f * one + 4.0f * two + 4.0f * three) / 13.0f);
    EXPECT_EQ(view().view().children.size(), 12u);
    EXPECT_NEAR(extents.extent(), 1000.0 * (extents.estimate() + 10.0) - 10.0, 0.01);
    // Far down, the rows on screen stay where they are while the rows around them are measured.
    ASSERT_TRUE(ui->scroll("tracks", 0.0f, -30000.0f));
    const std::size_t first = extents.rowAt(view().view().scroll.y.offset());
    const float firstY = rowWidget(first).frame.y;
    ui->layout({320, 340});
    EXPECT_EQ(rowWidget(first).frame.y, firstY);
    // A row measured earlier and changed out of view counts as the estimate until it is built again.
    const float before = extents.height(1);
    ASSERT_TRUE(ui->list("library.tracks").value().set(1, "lines", 3.0));
    EXPECT_EQ(extents.height(1), extents.estimate());
    ASSERT_TRUE(ui->scroll("tracks", 0.0f, 40000.0f));
    EXPECT_EQ(extents.height(1), three) << "measured again with three lines, not " << before;
    ASSERT_TRUE(ui->scroll("tracks", 0.0f, -30000.0f));
    // Every row shown is as tall as its lines, and the next starts after it.
    for (std::size_t i = 0; i + 1 < view().view().children.size(); ++i) {
        const Widget& row = *view().view().children[i];
        const Widget& next = *view().view().children[i + 1];
        EXPECT_FLOAT_EQ(next.frame.y, row.frame.y + row.frame.height + 10.0f);
    }
}

TEST_F(ListViewTest, WrappingLabelsInARowBreakAtTheRowsWidth) {
    // A sentence far wider than the 280-pixel row: measured at the row's width it takes several lines, and the row
    // is as tall as its title and those lines, so nothing runs past its bottom into the next row.
    load(3, "0", R"(<label class="blurb" wrap="true" text="A long sentence about the track that takes more than one line at the width of its row"/>)");
    const Widget& row = rowWidget(0);
    const Widget& title = *row.children[0];
    const Widget& blurb = *row.children[1];
    std::printf("row %.0f x %.0f: title %.0f tall, blurb %.0f x %.0f\n", row.frame.width, row.frame.height,
                title.frame.height, blurb.frame.width, blurb.frame.height);
    EXPECT_EQ(row.frame.width, 280.0f);
    EXPECT_LE(blurb.frame.width, row.frame.width);
    EXPECT_GE(blurb.frame.height, 2.0f * title.frame.height) << "the blurb did not wrap";
    EXPECT_FLOAT_EQ(row.frame.height, title.frame.height + blurb.frame.height);
    EXPECT_LE(blurb.frame.y + blurb.frame.height, row.frame.y + row.frame.height);
    EXPECT_FLOAT_EQ(rowWidget(1).frame.y, row.frame.y + row.frame.height + 10.0f);
}

TEST_F(ListViewTest, InputOnARecycledRowIsLetGoOf) {
    load(1000, "40", R"(<button class="play" text="Play" height="20"/>)");
    const Widget& button = *rowWidget(1).children[1];
    const float x = button.frame.x + 5.0f, y = button.frame.y + 5.0f;
    ui->handlePointer({PointerEvent::Type::Move, x, y});
    ASSERT_EQ(tree().input.hovered, &button);
    ui->handlePointer({PointerEvent::Type::Press, x, y});
    ASSERT_EQ(tree().input.pressed, &button);
    wheel(-5000.0f);
    EXPECT_EQ(tree().input.hovered, nullptr);
    EXPECT_EQ(tree().input.pressed, nullptr);
    EXPECT_EQ(tree().input.focused, nullptr);
    EXPECT_EQ(tree().input.scrollDrag.view, &view().view()) << "the view's own drag, which is no row's";
    ui->handlePointer({PointerEvent::Type::Release, x, y});  // reaches no freed widget
}

TEST_F(ListViewTest, RowsAreClippedToTheViewport) {
    load(1000);
    ASSERT_TRUE(ui->scroll("tracks", 0.0f, -70.0f));
    FrameDescription frame;
    UiInternals::prepareFrame(*ui, {320, 340}, 1.0f, frame);
    std::size_t clipped = 0;
    for (const DrawCommand& command : frame.commands) {
        if (!clipOf(command)) continue;
        ++clipped;
        EXPECT_EQ(*clipOf(command), (Rect{20.0f, 20.0f, 280.0f, 300.0f}));
    }
    EXPECT_GT(clipped, 20u);
}

}  // namespace
}  // namespace glint
