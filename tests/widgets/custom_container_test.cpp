// A widget type from C++ that holds children (WidgetType::Builder::children): laid out as a <stack> inside its
// frame, hit-tested and drawn over it, and a type that does not hold them refuses them.
#include <glint/Ui.h>
#include <glint/WidgetType.h>

#include "markup_loading.h"
#include "widgets/draw_list.h"
#include "widgets/ui_tree.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace glint {
namespace {

const WidgetType::DrawFunction kDrawNothing = [](const WidgetInstance&, WidgetCanvas&) {};

std::unique_ptr<Ui> load(const std::string& markup, const WidgetRegistry& registry) {
    return test::loadClean(markup, "cards.xml", registry);
}

std::string errorsOf(const std::string& markup, const WidgetRegistry& registry) {
    return test::loadErrors(markup, "cards.xml", registry);
}

// A card: a lit plate that holds other widgets, as a <stack> does.
WidgetRegistry cardRegistry() {
    WidgetRegistry registry;
    EXPECT_TRUE(registry.add(WidgetType::Builder("card")
                                 .children()
                                 .size(120, 60)
                                 .draw([](const WidgetInstance& card, WidgetCanvas& canvas) {
                                     SurfaceDraw plate;
                                     plate.rect = card.frame();
                                     canvas.surface(plate);
                                 })
                                 .build()
                                 .value()));
    EXPECT_TRUE(registry.add(WidgetType::Builder("badge").draw(kDrawNothing).build().value()));
    return registry;
}

TEST(CustomContainer, LaysOutItsChildrenAsAStackAndDrawsThemOverIt) {
    std::unique_ptr<Ui> ui = load(R"(<ui width="400" height="200">
  <column>
    <card id="card" padding="10" align="end">
      <button id="inside" width="40" height="20"/>
    </card>
    <card id="fitted"><toggle id="big" width="200" height="100"/></card>
  </column>
</ui>)",
                                  cardRegistry());
    ASSERT_TRUE(ui);
    ui->layout({400, 200});
    const UiTree& tree = ui->tree();
    const Widget& column = *tree.root.children.at(0);
    const Widget& card = *column.children.at(0);
    const Widget& inside = *card.children.at(0);
    EXPECT_EQ(card.frame, (Rect{0, 0, 120, 60})) << "auto size: at least the declared size";
    EXPECT_EQ(inside.frame, (Rect{70, 30, 40, 20})) << "aligned to the end inside the padding";
    EXPECT_EQ(column.children.at(1)->frame.width, 200.0f) << "auto size fits larger children";
    EXPECT_EQ(column.children.at(1)->frame.height, 100.0f);
    EXPECT_EQ(ui->hitTest(80.0f, 40.0f), "inside") << "a child is hit before its card";

    const std::vector<DrawCommand> commands = collectDrawList(tree);
    const auto plate = std::find_if(commands.begin(), commands.end(), [](const DrawCommand& c) {
        return std::holds_alternative<LitSurface>(c) && std::get<LitSurface>(c).rect == Rect{0, 0, 120, 60};
    });
    const auto button = std::find_if(commands.begin(), commands.end(), [](const DrawCommand& c) {
        return std::holds_alternative<LitSurface>(c) && std::get<LitSurface>(c).rect == Rect{70, 30, 40, 20};
    });
    ASSERT_NE(plate, commands.end());
    ASSERT_NE(button, commands.end());
    EXPECT_LT(plate - commands.begin(), button - commands.begin()) << "the child is drawn over its card";

    const std::string leaf = errorsOf(R"(<ui><badge><button/></badge></ui>)", cardRegistry());
    EXPECT_NE(leaf.find("<badge> cannot contain elements"), std::string::npos) << leaf;
}

}  // namespace
}  // namespace glint
