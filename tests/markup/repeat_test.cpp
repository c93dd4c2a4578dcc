// <repeat model="{list}">: one copy of its template per row, in the container that holds it, bound to the row
// ({item.FIELD}, {item.index}) and to data; each edit of the list touches only the rows it names (counted), nested
// repeats, two repeats in one container, reload, and every mistake reported at its place.
#include "markup_test_support.h"

#include "widgets/data_list.h"
#include "widgets/repeat.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

const char* kTracks = R"(<ui>
  <data>
    <value name="player.on" type="boolean"/>
    <list name="library.tracks">
      <field name="title" type="text"/>
      <field name="length" type="number"/>
      <item title="So What" length="562"/>
      <item title="Freddie Freeloader" length="589"/>
      <item title="Blue in Green" length="337"/>
    </list>
  </data>
  <column id="rows">
    <label id="header" text="Tracks"/>
    <repeat model="{library.tracks}">
      <row>
        <label text="{item.title}"/>
        <slider minimum="0" maximum="1000" value="{item.length}"/>
        <toggle checked="{player.on}"/>
      </row>
    </repeat>
    <label id="footer" text="End"/>
  </column>
</ui>)";

UiTree& treeOf(Ui& ui) { return UiInternals::tree(ui); }

// The titles the rows show, between the header and the footer.
std::vector<std::string> titles(Ui& ui) {
    std::vector<std::string> out;
    for (const auto& child : test::widgetById(treeOf(ui).root, "rows").children) {
        out.push_back(child->kind == WidgetKind::Row ? child->children[0]->text : "[" + child->text + "]");
    }
    return out;
}

TEST(Repeat, EachRowGetsACopyOfTheTemplateBetweenTheContainersOwnChildren) {
    std::unique_ptr<Ui> ui = test::loadClean(kTracks);
    ASSERT_TRUE(ui);
    EXPECT_EQ(titles(*ui), (std::vector<std::string>{"[Tracks]", "So What", "Freddie Freeloader", "Blue in Green", "[End]"}));
    const Widget& second = *test::widgetById(treeOf(*ui).root, "rows").children[2];
    EXPECT_FLOAT_EQ(second.children[1]->value, 589.0f);
    // Each copy has keys of its own, which the index finds.
    EXPECT_EQ(treeOf(*ui).widgets.find(second.key), &second);
    EXPECT_EQ(treeOf(*ui).widgets.find(second.children[2]->key), second.children[2].get());
}

TEST(Repeat, EachEditTouchesOnlyTheRowsItNames) {
    std::unique_ptr<Ui> ui = test::loadClean(kTracks);
    ListModel tracks = ui->list("library.tracks").value();
    std::vector<ListRow> hundred;
    for (int i = 0; i < 100; ++i) hundred.push_back({{"title", "Track " + std::to_string(i)}, {"length", i}});
    ASSERT_TRUE(tracks.reset(hundred));
    const Repeater& repeater = *treeOf(*ui).repeaters.at(0);
    ASSERT_EQ(repeater.rows(), 100u);
    const RowCounts start = repeater.counts();
    const Widget& rows = test::widgetById(treeOf(*ui).root, "rows");
    std::vector<const Widget*> before;
    for (const auto& child : rows.children) before.push_back(child.get());

    // An insert builds the one row's 4 widgets and sets its 2 item bindings; every other row keeps its widgets.
    ASSERT_TRUE(tracks.insert(50, {{"title", "New"}, {"length", 7}}));
    EXPECT_EQ(repeater.counts().widgetsBuilt - start.widgetsBuilt, 4u);
    EXPECT_EQ(repeater.counts().widgetsReleased, start.widgetsReleased);
    EXPECT_EQ(repeater.counts().propertiesSet - start.propertiesSet, 2u);
    EXPECT_EQ(rows.children[51]->children[0]->text, "New");
    for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(rows.children[i < 51 ? i : i + 1].get(), before[i]);

    // A changed field sets that one property of that one row.
    const RowCounts inserted = repeater.counts();
    ASSERT_TRUE(tracks.set(10, "title", std::string("Renamed")));
    EXPECT_EQ(repeater.counts().propertiesSet - inserted.propertiesSet, 1u);
    EXPECT_EQ(repeater.counts().widgetsBuilt, inserted.widgetsBuilt);
    EXPECT_EQ(rows.children[11]->children[0]->text, "Renamed");

    // A removal releases the row's widgets and nothing else.
    ASSERT_TRUE(tracks.remove(50));
    EXPECT_EQ(repeater.counts().widgetsReleased - inserted.widgetsReleased, 4u);
    EXPECT_EQ(repeater.counts().propertiesSet - inserted.propertiesSet, 1u);
    EXPECT_EQ(rows.children.size(), 102u);
    for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(rows.children[i].get(), before[i]);

    // A move moves the widgets themselves.
    ASSERT_TRUE(tracks.move(0, 99));
    EXPECT_EQ(rows.children[100].get(), before[1]);
    EXPECT_EQ(rows.children[1].get(), before[2]);
    EXPECT_EQ(repeater.counts().widgetsBuilt, inserted.widgetsBuilt);
}

TEST(Repeat, TheOrderFollowsEveryKindOfEdit) {
    std::unique_ptr<Ui> ui = test::loadClean(kTracks);
    ListModel tracks = ui->list("library.tracks").value();
    ASSERT_TRUE(tracks.append({{"title", "All Blues"}}));
    ASSERT_TRUE(tracks.move(3, 0));
    ASSERT_TRUE(tracks.remove(1, 2));
    EXPECT_EQ(titles(*ui), (std::vector<std::string>{"[Tracks]", "All Blues", "Blue in Green", "[End]"}));
    const std::vector<ListRow> none;
    ASSERT_TRUE(tracks.reset(none));
    EXPECT_EQ(titles(*ui), (std::vector<std::string>{"[Tracks]", "[End]"}));
    ASSERT_TRUE(tracks.insert(0, {{"title", "Flamenco Sketches"}}));
    EXPECT_EQ(titles(*ui), (std::vector<std::string>{"[Tracks]", "Flamenco Sketches", "[End]"}));
}

TEST(Repeat, DataBindingsInTheTemplateFollowTheModelInEveryRowAndARemovedRowLetsGo) {
    std::unique_ptr<Ui> ui = test::loadClean(kTracks);
    ListModel tracks = ui->list("library.tracks").value();
    Widget& rows = test::widgetById(treeOf(*ui).root, "rows");
    ASSERT_TRUE(ui->setData("player.on", true));
    for (std::size_t row = 1; row <= 3; ++row) EXPECT_TRUE(rows.children[row]->children[2]->checked);
    // A user's flip in one row is written to the model, which every row follows.
    applyUserInput(treeOf(*ui), *rows.children[2]->children[2], "checked", false);
    EXPECT_EQ(ui->data("player.on").value(), UiDataValue(false));
    EXPECT_FALSE(rows.children[1]->children[2]->checked);
    const std::size_t bindings = treeOf(*ui).behaviour.bindings.size();
    ASSERT_TRUE(tracks.remove(0, 3));
    EXPECT_EQ(treeOf(*ui).behaviour.bindings.size(), bindings - 3);
    ASSERT_TRUE(ui->setData("player.on", true));  // reaches no released widget
}

TEST(Repeat, ItemIndexCountsRowsAndFollowsInsertsBeforeIt) {
    std::unique_ptr<Ui> ui = test::loadClean(R"(<ui>
  <data>
    <list name="steps"><field name="name" type="text"/><item name="a"/><item name="b"/><item name="c"/></list>
  </data>
  <column id="rows">
    <repeat model="{steps}"><spacer width="{item.index}"/></repeat>
  </column>
</ui>)");
    ASSERT_TRUE(ui);
    const auto indices = [&] {
        std::vector<float> out;
        for (const auto& child : test::widgetById(treeOf(*ui).root, "rows").children) out.push_back(child->width.value);
        return out;
    };
    EXPECT_EQ(indices(), (std::vector<float>{0, 1, 2}));
    ListModel steps = ui->list("steps").value();
    ASSERT_TRUE(steps.insert(1, {{"name", "x"}}));
    EXPECT_EQ(indices(), (std::vector<float>{0, 1, 2, 3}));
    ASSERT_TRUE(steps.move(3, 0));
    EXPECT_EQ(indices(), (std::vector<float>{0, 1, 2, 3}));
    ASSERT_TRUE(steps.remove(0));
    EXPECT_EQ(indices(), (std::vector<float>{0, 1, 2}));
}

TEST(Repeat, ExpressionsReadTheRowAndAChangedFieldRecomputesOnlyWhatReadsIt) {
    const std::string markup = R"ui(<ui>
  <data>
    <value name="player.on" type="boolean"/>
    <list name="tracks">
      <field name="title" type="text"/><field name="length" type="number"/>
      <item title="So What" length="562"/>
    </list>
  </data>
  <column id="rows">
    <repeat model="{tracks}">
      <row><label text="{item.index + 1}. {item.title} ({item.length:m:ss})"/><spacer width="{item.length / 10}"/></row>
    </repeat>
  </column>
</ui>)ui";
    std::unique_ptr<Ui> ui = test::loadClean(markup);
    ASSERT_TRUE(ui);
    const Widget& row = *test::widgetById(treeOf(*ui).root, "rows").children[0];
    EXPECT_EQ(row.children[0]->text, "1. So What (9:22)");
    EXPECT_FLOAT_EQ(row.children[1]->width.value, 56.2f);
    ListModel tracks = ui->list("tracks").value();
    const RowCounts before = treeOf(*ui).repeaters[0]->counts();
    ASSERT_TRUE(tracks.set(0, "title", std::string("Milestones")));
    EXPECT_EQ(row.children[0]->text, "1. Milestones (9:22)");
    EXPECT_EQ(treeOf(*ui).repeaters[0]->counts().propertiesSet - before.propertiesSet, 1u);  // not the spacer

    std::string mixed = markup;
    mixed.replace(mixed.find("{item.length / 10}"), 18, "{player.on ? item.length : 0}");
    const UiLoadResult refused = test::loadMarkup(mixed);
    ASSERT_EQ(refused.diagnostics.size(), 1u) << test::printed(refused.diagnostics);
    EXPECT_EQ(refused.diagnostics[0].message, "a value that reads the row (item.*) cannot read data too; put what it "
                                              "needs from the data in the list's rows");
}

TEST(Repeat, NestedRepeatsShadowItemAndTwoRepeatsShareAContainer) {
    std::unique_ptr<Ui> ui = test::loadClean(R"(<ui>
  <data>
    <list name="albums"><field name="title" type="text"/><item title="Kind of Blue"/><item title="Sketches"/></list>
    <list name="formats"><field name="title" type="text"/><item title="LP"/><item title="CD"/></list>
  </data>
  <column id="shelf">
    <repeat model="{albums}">
      <column>
        <label text="{item.title}"/>
        <row><repeat model="{formats}"><label text="{item.title}"/></repeat></row>
      </column>
    </repeat>
    <label text="|"/>
    <repeat model="{formats}"><label text="{item.title}"/></repeat>
  </column>
</ui>)");
    ASSERT_TRUE(ui);
    const auto shelf = [&] {
        std::string out;
        for (const auto& child : test::widgetById(treeOf(*ui).root, "shelf").children) {
            if (child->kind == WidgetKind::Label) {
                out += child->text + " ";
                continue;
            }
            out += child->children[0]->text + "(";
            for (const auto& format : child->children[1]->children) out += format->text + ",";
            out += ") ";
        }
        return out;
    };
    EXPECT_EQ(shelf(), "Kind of Blue(LP,CD,) Sketches(LP,CD,) | LP CD ");
    ListModel formats = ui->list("formats").value();
    ASSERT_TRUE(formats.append({{"title", "Tape"}}));
    ListModel albums = ui->list("albums").value();
    ASSERT_TRUE(albums.insert(0, {{"title", "Milestones"}}));
    EXPECT_EQ(shelf(), "Milestones(LP,CD,Tape,) Kind of Blue(LP,CD,Tape,) Sketches(LP,CD,Tape,) | LP CD Tape ");
    ASSERT_TRUE(albums.remove(1));
    ASSERT_TRUE(formats.remove(0));
    EXPECT_EQ(shelf(), "Milestones(CD,Tape,) Sketches(CD,Tape,) | CD Tape ");
}

TEST(Repeat, AReloadRebuildsTheRowsFromTheListItKeeps) {
    const auto folder = test::scratchFolder("repeat-reload");
    const std::string path = test::writeText(folder / "ui.xml", kTracks);
    UiLoadResult loaded = Ui::loadFile(path);
    ASSERT_TRUE(loaded.ui) << test::printed(loaded.diagnostics);
    Ui& ui = *loaded.ui;
    ListModel tracks = ui.list("library.tracks").value();
    ASSERT_TRUE(tracks.append({{"title", "All Blues"}}));
    std::string edited = kTracks;
    edited.replace(edited.find("text=\"Tracks\""), 13, "text=\"Kind of Blue\"");
    test::writeText(folder / "ui.xml", edited);
    ASSERT_TRUE(ui.reload().empty());
    EXPECT_EQ(titles(ui), (std::vector<std::string>{"[Kind of Blue]", "So What", "Freddie Freeloader", "Blue in Green",
                                                    "All Blues", "[End]"}));
    // Only the new tree follows the list and the model.
    ASSERT_TRUE(tracks.remove(0));
    ASSERT_TRUE(ui.setData("player.on", true));
    EXPECT_EQ(titles(ui).size(), 5u);
}

TEST(Repeat, EveryMistakeIsReportedAtItsPlace) {
    const UiLoadResult result = test::loadMarkup(R"(<ui>
  <data>
    <value name="player.volume" type="number"/>
    <list name="library.tracks"><field name="title" type="text"/></list>
  </data>
  <column>
    <repeat model="{library.tracks}"><label text="{item.titel}"/></repeat>
    <repeat model="{library.tracks}"/>
    <repeat model="{library.tracks}"><label/><label/></repeat>
    <repeat model="{player.volume}"><label/></repeat>
    <repeat model="{library.track}"><label/></repeat>
    <repeat model="library.tracks"><label/></repeat>
    <repeat model="{library.tracks}"><label id="title" text="{item.index}"/></repeat>
    <label text="{item.title}"/>
  </column>
</ui>)");
    EXPECT_FALSE(result.ui);
    std::vector<std::string> messages;
    for (const Diagnostic& d : result.diagnostics) {
        messages.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message);
    }
    const std::vector<std::string> expected = {
        "7:52: the row has no field 'titel'; did you mean 'title'?",
        "8:5: <repeat> has no template: give it one widget, which each row of the list gets a copy of",
        "9:46: <repeat> takes one template, and this is a second: put the row's widgets in one <row>, <column> or <stack>",
        "10:20: 'player.volume' is a value, not a list: <repeat> repeats the rows of a <list> in <data>",
        "11:20: unknown list 'library.track'; did you mean 'library.tracks'?",
        "12:20: invalid value 'library.tracks' for 'model': expected a list as {path}, such as {library.tracks}",
        "13:49: an id names one widget, and every row of a <repeat> gets a copy of this one: give it a class, and bind "
        "what differs to {item.FIELD}",
        "14:19: 'item.title' names a row's field, which only a <repeat>'s template can",
    };
    EXPECT_EQ(messages, expected) << test::printed(result.diagnostics);
}

// A <list-view> takes its template and its model as a <repeat> does, and needs a height it does not take from its
// content, in containers whose heights are not their content's either.
TEST(ListViewMarkup, EveryMistakeIsReportedAtItsPlace) {
    const UiLoadResult result = test::loadMarkup(R"(<ui>
  <data>
    <value name="count" type="number"/>
    <list name="tracks"><field name="title" type="text"/></list>
  </data>
  <column>
    <list-view model="{tracks}" width="200"><label text="{item.title}"/></list-view>
    <list-view model="{tracks}" width="200" height="fill"><label text="{item.title}"/></list-view>
    <list-view model="{count}" width="200" height="100"><label/></list-view>
    <list-view model="{tracks}" width="200" height="100"/>
    <list-view model="{tracks}" width="200" height="100"><label text="{item.titel}"/><label/></list-view>
    <list-view width="200" height="100"><label/></list-view>
    <repeat model="{tracks}"><list-view model="{tracks}" height="40"><label/></list-view></repeat>
    <list-view model="{tracks}" width="fill" height="100"><label text="{item.title}"/></list-view>
    <list-view model="{tracks}" height="100"><label text="{item.title}"/></list-view>
  </column>
  <list-view model="{tracks}" width="50%" height="50%"><label text="{item.title}"/></list-view>
</ui>)");
    EXPECT_FALSE(result.ui);
    std::vector<std::string> messages;
    for (const Diagnostic& d : result.diagnostics) {
        messages.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message);
    }
    const std::vector<std::string> expected = {
        "7:5: <list-view> has no height: it shows as many rows as its height holds; give it height=\"N\", a "
        "percentage or fill",
        "8:5: <list-view> takes its height from a container whose height comes from its content: give the list view "
        "a height in pixels, or the container one",
        "9:23: 'count' is a value, not a list: <list-view> shows the rows of a <list> in <data>",
        "10:5: <list-view> has no template: give it one widget, which each row of the list gets a copy of",
        "11:72: the row has no field 'titel'; did you mean 'title'?",
        "11:86: <list-view> takes one template, and this is a second: put the row's widgets in one <row>, <column> or "
        "<stack>",
        "12:5: missing required attribute 'model' on <list-view>",
        "13:30: a <list-view> cannot be inside a <repeat>'s or another <list-view>'s template: put it beside the "
        "repeat, or show the inner rows with a <repeat>",
        "14:5: <list-view> takes its width from a container whose width comes from its content: give the list view "
        "a width in pixels, or the container one",
        "15:5: <list-view> has no width: it shows as many rows as its width holds; give it width=\"N\", a "
        "percentage or fill",
    };
    EXPECT_EQ(messages, expected) << test::printed(result.diagnostics);
}

}  // namespace
}  // namespace glint
