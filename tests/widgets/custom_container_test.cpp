// A widget type from C++ that holds children (WidgetType::Builder::children): laid out as a <stack> inside its
// frame, hit-tested and drawn over it, and a type that does not hold them refuses them; the outline a type gives
// its focus ring; its colours in linear light.
#include <glint/Ui.h>
#include <glint/WidgetType.h>

#include "markup_loading.h"
#include "widgets/draw_list.h"
#include "markup/ui_internals.h"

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
    const UiTree& tree = UiInternals::tree(*ui);
    const Widget& column = *tree.root.children.at(0);
    const Widget& card = *column.children.at(0);
    const Widget& inside = *card.children.at(0);
    EXPECT_EQ(card.frame, (Rect{0, 0, 120, 60})) << "auto size: at least the declared size";
    EXPECT_EQ(inside.frame, (Rect{70, 30, 40, 20})) << "aligned to the end inside the padding";
    EXPECT_EQ(column.children.at(1)->frame.width, 200.0f) << "auto size fits larger children";
    EXPECT_EQ(column.children.at(1)->frame.height, 100.0f);
    EXPECT_EQ(ui->hitTest(80.0f, 40.0f), "inside") << "a child is hit before its card";

    std::vector<DrawCommand> commands;
    collectDrawList(tree, commands);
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

// A round dial declares the circle it draws as its focus outline; a type that declares none gets the frame and its
// corner-radius.
TEST(CustomWidgetFocus, TheKeyboardsRingFollowsTheOutlineTheTypeDeclares) {
    WidgetRegistry registry;
    ASSERT_TRUE(registry.add(WidgetType::Builder("dial")
                                 .interactive()
                                 .size(80, 60)
                                 .focusOutline([](const WidgetInstance& dial) {
                                     const UiRect f = dial.frame();
                                     const float side = std::min(f.width, f.height);
                                     return FocusOutline{{f.x + 0.5f * (f.width - side), f.y + 0.5f * (f.height - side),
                                                          side, side},
                                                         0.5f * side};
                                 })
                                 .draw(kDrawNothing)
                                 .build()
                                 .value()));
    ASSERT_TRUE(registry.add(WidgetType::Builder("pad").interactive().size(80, 60).draw(kDrawNothing).build().value()));
    std::unique_ptr<Ui> ui = load(R"(<ui width="200" height="60">
  <row><dial id="gain"/><pad id="level" corner-radius="6"/></row>
</ui>)", registry);
    ASSERT_TRUE(ui);
    ui->layout({200, 60});
    const auto ring = [&]() -> std::optional<FocusRing> {
        std::vector<DrawCommand> commands;
        collectDrawList(UiInternals::tree(*ui), commands);
        for (const DrawCommand& command : commands) {
            if (const FocusRing* found = std::get_if<FocusRing>(&command)) return *found;
        }
        return std::nullopt;
    };
    ASSERT_TRUE(ui->handleKey(NavigationKey::Tab));
    ASSERT_EQ(ui->focusedId(), "gain");
    ASSERT_TRUE(ring());
    EXPECT_EQ(ring()->rect, (Rect{10.0f, 0.0f, 60.0f, 60.0f})) << "the dial's circle, centred in its 80x60 frame";
    EXPECT_FLOAT_EQ(ring()->cornerRadius, 30.0f);
    ASSERT_TRUE(ui->handleKey(NavigationKey::Tab));
    ASSERT_EQ(ui->focusedId(), "level");
    ASSERT_TRUE(ring());
    EXPECT_EQ(ring()->rect, (Rect{80.0f, 0.0f, 80.0f, 60.0f})) << "the frame";
    EXPECT_FLOAT_EQ(ring()->cornerRadius, 6.0f);
}

// linearColor is the colour property decoded from sRGB: what emission takes.
TEST(CustomWidgetColour, LinearColorDecodesTheSrgbProperty) {
    WidgetRegistry registry;
    glm::vec3 seen{-1.0f};
    ASSERT_TRUE(registry.add(WidgetType::Builder("lamp")
                                 .color("accent", {1.0f, 0.6f, 0.1f, 1.0f})
                                 .draw([&seen](const WidgetInstance& lamp, WidgetCanvas&) { seen = lamp.linearColor("accent"); })
                                 .build()
                                 .value()));
    std::unique_ptr<Ui> ui = load(R"(<ui width="100" height="100"><lamp/></ui>)", registry);
    ASSERT_TRUE(ui);
    ui->layout({100, 100});
    std::vector<DrawCommand> commands;
    collectDrawList(UiInternals::tree(*ui), commands);
    EXPECT_FLOAT_EQ(seen.r, 1.0f);
    EXPECT_NEAR(seen.g, 0.318547f, 1e-5f);  // ((0.6 + 0.055) / 1.055)^2.4
    EXPECT_NEAR(seen.b, 0.0100228f, 1e-6f);  // 0.1 is above the linear segment's 0.04045 too
}

}  // namespace
}  // namespace glint
