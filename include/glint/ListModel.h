#pragma once
// A list in a UI's data model (<list name="library.tracks"> in <data>): rows of typed fields, which <repeat> and
// <list-view> show a widget per row of. The application fills and edits it through a ListModel, reached by
// Ui::list(path); every edit is one notification, which names the rows it changed so that views redo only those.
#include <glint/DataValue.h>
#include <glint/Export.h>
#include <glint/Result.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace glint {

// What a field holds; an image is the path of a picture, as text, resolved against the UI file as <image src> is.
enum class ListFieldType { Number, Boolean, Text, Color, Image };

struct ListField {
    std::string name;
    ListFieldType type = ListFieldType::Text;
    bool operator==(const ListField&) const = default;
};

// One field of a row being added: {"title", "Blue in Green"}, {"length", 337}. Any integer or floating-point
// number sets a number field.
struct ListFieldValue {
    std::string field;
    UiDataValue value;

    ListFieldValue(std::string name, UiDataValue given) : field(std::move(name)), value(std::move(given)) {}
    ListFieldValue(std::string name, const char* text) : field(std::move(name)), value(std::string(text)) {}
    template <typename Number>
        requires(std::is_arithmetic_v<Number> && !std::is_same_v<Number, bool> && !std::is_same_v<Number, char>)
    ListFieldValue(std::string name, Number number) : field(std::move(name)), value(static_cast<double>(number)) {}
};
// A row by field name; the fields it leaves out take their type's default (0, false, empty text, transparent).
using ListRow = std::vector<ListFieldValue>;

// What one edit did, in the row indices of the list as it was before the edit (Inserted: as it is after).
struct ListChange {
    enum class Kind {
        Inserted,  // rows [row, row + count) are new
        Removed,   // rows [row, row + count) are gone
        Moved,     // the row at `row` is now at `to`; the rows between shifted by one toward `row`
        Changed,   // field `field` of row `row` has a new value
        Reset,     // every row was replaced; `count` rows are held now
    };
    Kind kind = Kind::Reset;
    std::size_t row = 0;
    std::size_t count = 0;
    std::size_t to = 0;
    std::size_t field = 0;  // an index into ListModel::fields()
    bool operator==(const ListChange&) const = default;
};

class DataList;   // the toolkit's list, behind the handle
class DataModel;  // the model that holds it

// A handle on one list of a Ui's data model. It stays valid while the Ui lives and across reload(), which keeps
// the rows (a reload that changes the list's fields replaces them with the file's, and observers hear a Reset).
// Each edit is checked whole and either done, telling every observer once, or refused, changing nothing, with
// an error that names the list, the row and the field: "list 'library.tracks': row 7 is out of range (it holds
// 5 rows)". Reading a row is O(1) at any length.
class GLINT_API ListModel {
public:
    using ObserverId = std::uint64_t;

    const std::string& path() const;
    std::size_t size() const;
    const std::vector<ListField>& fields() const;
    Result<UiDataValue> value(std::size_t row, std::string_view field) const;

    Result<void> append(const ListRow& row);
    // Before row `at` (size() appends).
    Result<void> insert(std::size_t at, const ListRow& row);
    Result<void> remove(std::size_t at, std::size_t count = 1);
    // Takes the row at `from` out and puts it back so that it is at `to`.
    Result<void> move(std::size_t from, std::size_t to);
    // Setting the value a field already holds tells nobody.
    Result<void> set(std::size_t row, std::string_view field, UiDataValue value);
    Result<void> reset(std::span<const ListRow> rows);

    // `observer` hears every later edit, from this handle or another. Unobserve before anything it captures dies;
    // an empty observer observes nothing and gets id 0, which unobserve ignores.
    ObserverId observe(std::function<void(const ListChange&)> observer);
    void unobserve(ObserverId id);

    ListModel(std::shared_ptr<DataModel> model, DataList& list);  // Ui::list makes one

private:
    std::shared_ptr<DataModel> model_;  // keeps the list alive
    DataList* list_;
};

}  // namespace glint
