// Lists in <data>: typed fields and default rows in markup, the C++ ListModel (Ui::list) that edits them with
// one notification per edit and errors that name the list, row and field, and their life across Ui::reload().
#include "markup_test_support.h"

#include "widgets/data_list.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

const char* kLibrary = R"(<ui>
  <data>
    <list name="library.tracks">
      <field name="title" type="text"/>
      <field name="length" type="number"/>
      <field name="liked" type="boolean"/>
      <field name="accent" type="color"/>
      <field name="cover" type="image"/>
      <item title="So What" length="562" liked="true" accent="#ff8800"/>
      <item title="Blue in Green" cover="covers/kind.png"/>
    </list>
  </data>
</ui>)";

std::vector<std::string> messagesOf(const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> out;
    for (const Diagnostic& d : diagnostics) {
        out.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message);
    }
    return out;
}

TEST(ListData, DefaultRowsTakeTheirAttributesAndTheTypesDefaultsForTheRest) {
    std::unique_ptr<Ui> ui = test::loadClean(kLibrary);
    ASSERT_TRUE(ui);
    Result<ListModel> tracks = ui->list("library.tracks");
    ASSERT_TRUE(tracks) << tracks.error();
    ASSERT_EQ(tracks.value().size(), 2u);
    const std::vector<ListField> fields = {{"title", ListFieldType::Text},   {"length", ListFieldType::Number},
                                           {"liked", ListFieldType::Boolean}, {"accent", ListFieldType::Color},
                                           {"cover", ListFieldType::Image}};
    EXPECT_EQ(tracks.value().fields(), fields);
    EXPECT_EQ(tracks.value().value(0, "title").value(), UiDataValue(std::string("So What")));
    EXPECT_EQ(tracks.value().value(0, "length").value(), UiDataValue(562.0));
    EXPECT_EQ(tracks.value().value(0, "liked").value(), UiDataValue(true));
    EXPECT_EQ(tracks.value().value(0, "accent").value(), UiDataValue(glm::vec4(1.0f, 136.0f / 255.0f, 0.0f, 1.0f)));
    EXPECT_EQ(tracks.value().value(0, "cover").value(), UiDataValue(std::string()));
    EXPECT_EQ(tracks.value().value(1, "length").value(), UiDataValue(0.0));
    EXPECT_EQ(tracks.value().value(1, "liked").value(), UiDataValue(false));
    EXPECT_EQ(tracks.value().value(1, "accent").value(), UiDataValue(glm::vec4(0.0f)));
    EXPECT_EQ(tracks.value().value(1, "cover").value(), UiDataValue(std::string("covers/kind.png")));
}

TEST(ListData, EveryEditIsOneNotificationNamingItsRows) {
    std::unique_ptr<Ui> ui = test::loadClean(kLibrary);
    ASSERT_TRUE(ui);
    ListModel tracks = ui->list("library.tracks").value();
    std::vector<ListChange> heard;
    const ListModel::ObserverId id = tracks.observe([&](const ListChange& change) { heard.push_back(change); });
    using Kind = ListChange::Kind;

    ASSERT_TRUE(tracks.append({{"title", "Freddie Freeloader"}, {"length", 589}}));
    ASSERT_TRUE(tracks.insert(0, {{"title", "Intro"}}));
    ASSERT_TRUE(tracks.set(2, "liked", true));
    ASSERT_TRUE(tracks.set(2, "liked", true));  // the value it holds: nobody hears
    ASSERT_TRUE(tracks.move(0, 3));
    ASSERT_TRUE(tracks.remove(1, 2));
    const std::vector<ListChange> expected = {
        {Kind::Inserted, 2, 1, 0, 0}, {Kind::Inserted, 0, 1, 0, 0}, {Kind::Changed, 2, 1, 0, 2},
        {Kind::Moved, 0, 1, 3, 0},    {Kind::Removed, 1, 2, 0, 0},
    };
    EXPECT_EQ(heard, expected);
    // Before the removal: So What, Blue in Green, Freddie Freeloader, Intro; after it the first and the last.
    ASSERT_EQ(tracks.size(), 2u);
    EXPECT_EQ(tracks.value(0, "title").value(), UiDataValue(std::string("So What")));
    EXPECT_EQ(tracks.value(1, "title").value(), UiDataValue(std::string("Intro")));

    const std::vector<ListRow> rows = {{{"title", "A"}}, {{"title", "B"}}, {{"title", "C"}}};
    ASSERT_TRUE(tracks.reset(rows));
    EXPECT_EQ(heard.back(), (ListChange{Kind::Reset, 0, 3, 0, 0}));
    EXPECT_EQ(heard.size(), expected.size() + 1);
    tracks.unobserve(id);
    ASSERT_TRUE(tracks.remove(0));
    EXPECT_EQ(heard.size(), expected.size() + 1);
}

TEST(ListData, MoveTakesTheRowOutAndPutsItWhereToSaysInEitherDirection) {
    std::unique_ptr<Ui> ui = test::loadClean(kLibrary);
    ListModel tracks = ui->list("library.tracks").value();
    const std::vector<ListRow> rows = {{{"length", 0}}, {{"length", 1}}, {{"length", 2}}, {{"length", 3}}};
    ASSERT_TRUE(tracks.reset(rows));
    const auto order = [&] {
        std::string out;
        for (std::size_t row = 0; row < tracks.size(); ++row) {
            out += std::to_string(static_cast<int>(std::get<double>(tracks.value(row, "length").value())));
        }
        return out;
    };
    ASSERT_TRUE(tracks.move(1, 3));
    EXPECT_EQ(order(), "0231");
    ASSERT_TRUE(tracks.move(3, 0));
    EXPECT_EQ(order(), "1023");
}

TEST(ListData, RefusedEditsChangeNothingTellNobodyAndNameTheListRowAndField) {
    std::unique_ptr<Ui> ui = test::loadClean(kLibrary);
    ListModel tracks = ui->list("library.tracks").value();
    int heard = 0;
    tracks.observe([&](const ListChange&) { ++heard; });

    EXPECT_EQ(tracks.set(1, "length", std::string("long")).error(),
              "list 'library.tracks' row 1: field 'length' is number; the value given is text");
    EXPECT_EQ(tracks.set(5, "length", 3.0).error(), "list 'library.tracks': row 5 is out of range (it holds 2 rows)");
    EXPECT_EQ(tracks.set(0, "titel", std::string("x")).error(),
              "list 'library.tracks' row 0: no field 'titel'; did you mean 'title'?");
    EXPECT_EQ(tracks.append({{"title", "x"}, {"liked", 1}}).error(),
              "list 'library.tracks' row 2: field 'liked' is boolean; the value given is number");
    EXPECT_EQ(tracks.insert(3, {}).error(), "list 'library.tracks': cannot insert before row 3 (it holds 2 rows)");
    EXPECT_EQ(tracks.remove(1, 2).error(), "list 'library.tracks': rows 1 to 2 are out of range (it holds 2 rows)");
    EXPECT_EQ(tracks.move(0, 2).error(), "list 'library.tracks': row 2 is out of range (it holds 2 rows)");
    const std::vector<ListRow> rows = {{{"title", "A"}}, {{"length", "B"}}};
    EXPECT_EQ(tracks.reset(rows).error(),
              "list 'library.tracks' row 1: field 'length' is number; the value given is text");
    EXPECT_EQ(tracks.value(0, "lenght").error(), "list 'library.tracks' row 0: no field 'lenght'; did you mean 'length'?");
    EXPECT_EQ(heard, 0);
    EXPECT_EQ(tracks.size(), 2u);
    EXPECT_EQ(tracks.value(1, "title").value(), UiDataValue(std::string("Blue in Green")));
}

TEST(ListData, UiListNamesAnUndeclaredPathOrAValue) {
    std::unique_ptr<Ui> ui = test::loadClean(R"(<ui>
  <data>
    <value name="player.volume" type="number"/>
    <list name="library.tracks"><field name="title" type="text"/></list>
  </data>
</ui>)");
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->list("library.track").error(), "no list 'library.track' is declared; did you mean 'library.tracks'?");
    EXPECT_EQ(ui->list("player.volume").error(), "data 'player.volume' is a value, not a list; read it with Ui::data");
    EXPECT_EQ(ui->setData("library.tracks", 1).error(),
              "data 'library.tracks' is a list, not a value; edit it through Ui::list");
}

TEST(ListData, RowsAndObserversSurviveAReloadAndNewFieldsResetToTheFilesRows) {
    const auto folder = test::scratchFolder("list-reload");
    const std::string path = test::writeText(folder / "ui.xml", kLibrary);
    UiLoadResult loaded = Ui::loadFile(path);
    ASSERT_TRUE(loaded.ui) << test::printed(loaded.diagnostics);
    Ui& ui = *loaded.ui;
    ListModel tracks = ui.list("library.tracks").value();
    std::vector<ListChange> heard;
    tracks.observe([&](const ListChange& change) { heard.push_back(change); });
    ASSERT_TRUE(tracks.append({{"title", "Flamenco Sketches"}}));

    std::string edited = kLibrary;
    edited.replace(edited.find("<item title=\"So What\""), 5, "<item");  // same fields, other default rows
    test::writeText(folder / "ui.xml", edited);
    EXPECT_TRUE(ui.reload().empty());
    EXPECT_EQ(ui.list("library.tracks").value().size(), 3u);  // what the application put there stays
    EXPECT_EQ(tracks.size(), 3u);                             // and the handle still reaches it
    ASSERT_EQ(heard.size(), 1u);

    test::writeText(folder / "ui.xml", R"(<ui>
  <data>
    <list name="library.tracks">
      <field name="title" type="text"/>
      <item title="Only"/>
    </list>
  </data>
</ui>)");
    EXPECT_TRUE(ui.reload().empty());
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks.value(0, "title").value(), UiDataValue(std::string("Only")));
    ASSERT_EQ(heard.size(), 2u);
    EXPECT_EQ(heard.back(), (ListChange{ListChange::Kind::Reset, 0, 1, 0, 0}));
    ASSERT_TRUE(tracks.append({{"title", "Two"}}));
    EXPECT_EQ(heard.size(), 3u);
}

TEST(ListData, MistakesInAListAreEachReportedAtTheirPlace) {
    const UiLoadResult result = test::loadMarkup(R"(<ui>
  <data>
    <list name="library.tracks">
      <field name="title" type="txt"/>
      <field name="length" type="number"/>
      <field name="length" type="text"/>
      <field name="index" type="number"/>
      <item length="long" titel="x"/>
    </list>
    <list name="library.albums">
      <field name="year" type="number"/>
      <item year="1959" yaer="1"/>
      <field name="count" type="number"/>
    </list>
    <list name="empty"/>
    <value name="library.albums" type="text"/>
  </data>
</ui>)");
    EXPECT_FALSE(result.ui);
    // 'titel' is not reported: with the type of 'title' wrong, the fields are not all known.
    const std::vector<std::string> expected = {
        "4:33: invalid value 'txt' for 'type': expected one of number, boolean, text, color, image; did you mean 'text'?",
        "6:20: field 'length' is declared twice",
        "7:20: a field cannot be called 'index': {item.index} is the row's number",
        "8:21: invalid value 'long' for 'length': expected a number",
        "12:25: unknown field 'yaer' on <item>; did you mean 'year'?",
        "13:7: <field> elements come before the list's <item>s",
        "15:5: <list> declares no fields; give it <field name=\"...\" type=\"...\"/> elements",
        "16:18: data 'library.albums' is declared twice",
    };
    EXPECT_EQ(messagesOf(result.diagnostics), expected) << test::printed(result.diagnostics);
}

}  // namespace
}  // namespace glint
