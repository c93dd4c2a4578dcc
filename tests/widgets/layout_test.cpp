#include "widgets/layout.h"

#include <gtest/gtest.h>

#include <vector>

namespace glint {
namespace {

std::unique_ptr<Widget> box(Length width, Length height) {
    auto widget = std::make_unique<Widget>();
    widget->kind = WidgetKind::Button;
    widget->width = width;
    widget->height = height;
    return widget;
}

constexpr Length px(float v) { return {Length::Unit::Pixels, v}; }
constexpr Length fill() { return {Length::Unit::Fill, 0.0f}; }

TEST(Layout, RowSharesLeftoverSpaceAmongFillChildren) {
    Widget row;
    row.kind = WidgetKind::Row;
    row.width = fill();
    row.padding = 10;
    row.spacing = 5;
    row.children.push_back(box(px(100), px(20)));
    row.children.push_back(box(fill(), px(20)));
    row.children.push_back(box(fill(), px(20)));
    layout(row, {0, 0, 320, 50}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(row.frame.width, 320);
    // 320 - 2*10 padding - 2*5 spacing - 100 fixed = 190, shared by two fill children.
    EXPECT_FLOAT_EQ(row.children[1]->frame.width, 95);
    EXPECT_FLOAT_EQ(row.children[1]->frame.x, 115);
    EXPECT_FLOAT_EQ(row.children[2]->frame.x, 215);
    EXPECT_FLOAT_EQ(row.children[2]->frame.y, 10);
}

TEST(Layout, ColumnCentresChildrenOnTheCrossAxis) {
    Widget column;
    column.kind = WidgetKind::Column;
    column.alignment = Alignment::Center;
    column.width = fill();
    column.height = fill();
    column.children.push_back(box(px(200), px(64)));
    layout(column, {0, 0, 320, 180}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(column.children[0]->frame.x, 60);
    EXPECT_FLOAT_EQ(column.children[0]->frame.y, 0);
}

TEST(Layout, AutoSizedContainersWrapTheirChildren) {
    Widget column;
    column.kind = WidgetKind::Column;
    column.padding = 4;
    column.spacing = 2;
    column.children.push_back(box(px(30), px(10)));
    column.children.push_back(box(px(50), px(10)));
    column.children.push_back(box(px(70), px(10)));
    column.children.back()->visible = false;  // invisible widgets take no space
    const MeasuredSize size = measure(column, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(size.width, 58);
    EXPECT_FLOAT_EQ(size.height, 30);
}

TEST(Layout, PercentagesResolveAgainstTheParent) {
    Widget stack;
    stack.kind = WidgetKind::Stack;
    stack.alignment = Alignment::End;
    stack.width = fill();
    stack.height = fill();
    stack.children.push_back(box({Length::Unit::Percent, 50}, {Length::Unit::Percent, 25}));
    layout(stack, {0, 0, 400, 200}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(stack.children[0]->frame.width, 200);
    EXPECT_FLOAT_EQ(stack.children[0]->frame.height, 50);
    EXPECT_FLOAT_EQ(stack.children[0]->frame.x, 200);
    EXPECT_FLOAT_EQ(stack.children[0]->frame.y, 150);
}

// Three 40-pixel children in a 200-pixel row with 10 of spacing leave 200 - 120 - 20 = 60 pixels over.
Widget justifiedRow(Justification justification) {
    Widget row;
    row.kind = WidgetKind::Row;
    row.width = px(200);
    row.height = px(20);
    row.spacing = 10;
    row.justification = justification;
    for (int i = 0; i < 3; ++i) row.children.push_back(box(px(40), px(20)));
    layout(row, {0, 0, 200, 20}, *bundledTextMeasurer());
    return row;
}

std::vector<float> childXs(const Widget& line) {
    std::vector<float> xs;
    for (const auto& child : line.children) xs.push_back(child->frame.x);
    return xs;
}

TEST(Layout, JustifyPlacesChildrenAlongTheMainAxis) {
    EXPECT_EQ(childXs(justifiedRow(Justification::Start)), (std::vector<float>{0, 50, 100}));
    EXPECT_EQ(childXs(justifiedRow(Justification::Center)), (std::vector<float>{30, 80, 130}));
    EXPECT_EQ(childXs(justifiedRow(Justification::End)), (std::vector<float>{60, 110, 160}));
    // The 60 over go between the children: 10 + 30 each.
    EXPECT_EQ(childXs(justifiedRow(Justification::SpaceBetween)), (std::vector<float>{0, 80, 160}));

    // A column centres along its height; fill children leave nothing over to justify.
    Widget column;
    column.kind = WidgetKind::Column;
    column.height = px(100);
    column.justification = Justification::Center;
    column.children.push_back(box(px(10), px(30)));
    layout(column, {0, 0, 50, 100}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(column.children[0]->frame.y, 35);
    column.children.push_back(box(px(10), fill()));
    layout(column, {0, 0, 50, 100}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(column.children[0]->frame.y, 0);
    EXPECT_FLOAT_EQ(column.children[1]->frame.height, 70);
}

// A wrapping row of 100 pixels takes two 40-pixel children a line (40 + 10 + 40 = 90; a third would need 140), and
// asks for the depth of its lines: 20 + 10 + 30 (the second line's deepest child) = 60.
TEST(Layout, AWrappingRowFlowsOntoFurtherLines) {
    Widget row;
    row.kind = WidgetKind::Row;
    row.wrap = true;
    row.width = px(100);
    row.spacing = 10;
    row.children.push_back(box(px(40), px(20)));
    row.children.push_back(box(px(40), px(20)));
    row.children.push_back(box(px(40), px(30)));
    row.children.push_back(box(px(40), px(20)));
    EXPECT_FLOAT_EQ(measure(row, *bundledTextMeasurer()).height, 60);
    layout(row, {0, 0, 300, 300}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(row.frame.height, 60);
    EXPECT_EQ(childXs(row), (std::vector<float>{0, 50, 0, 50}));
    EXPECT_FLOAT_EQ(row.children[1]->frame.y, 0);
    EXPECT_FLOAT_EQ(row.children[2]->frame.y, 30);
    EXPECT_FLOAT_EQ(row.children[3]->frame.y, 30);
    // Without wrap the same children run past the row's width.
    row.wrap = false;
    layout(row, {0, 0, 300, 300}, *bundledTextMeasurer());
    EXPECT_EQ(childXs(row), (std::vector<float>{0, 50, 100, 150}));
}

TEST(Layout, MinAndMaxBoundTheResolvedSize) {
    Widget row;
    row.kind = WidgetKind::Row;
    row.width = px(300);
    row.children.push_back(box(fill(), px(20)));
    row.children.push_back(box(fill(), px(20)));
    row.children[0]->maxWidth = 100;  // a fill share of 150 held at 100; the 50 are not given to the other
    row.children[1]->minHeight = 32;
    layout(row, {0, 0, 300, 100}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(row.children[0]->frame.width, 100);
    EXPECT_FLOAT_EQ(row.children[1]->frame.x, 100);
    EXPECT_FLOAT_EQ(row.children[1]->frame.width, 150);
    EXPECT_FLOAT_EQ(row.children[1]->frame.height, 32);
    EXPECT_FLOAT_EQ(measure(row, *bundledTextMeasurer()).height, 32) << "the row measures its bounded child";

    // A percentage and a measured size are bounded too; a max below the min wins.
    Widget stack;
    stack.kind = WidgetKind::Stack;
    stack.width = fill();
    stack.height = fill();
    stack.children.push_back(box({Length::Unit::Percent, 90}, {Length::Unit::Auto, 0}));
    stack.children[0]->maxWidth = 250;
    stack.children[0]->minWidth = 300;
    stack.children[0]->maxHeight = 40;
    layout(stack, {0, 0, 400, 200}, *bundledTextMeasurer());
    EXPECT_FLOAT_EQ(stack.children[0]->frame.width, 250);
    EXPECT_FLOAT_EQ(stack.children[0]->frame.height, 40);  // a button asks for 48
}

}  // namespace
}  // namespace glint
