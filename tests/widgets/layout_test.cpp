#include "widgets/layout.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace glint
