#pragma once
// A list of the data model (<list> in <data>, glint::ListModel in C++): rows of typed fields, each row one array
// of its values, found by index in O(1). Inserting or removing a row moves pointers, not values: in the middle
// of 100,000 rows that is about ten times quicker than one array of every value row after row, which reads all
// rows 1.5 times quicker and loads at the same speed (bench/list_bench.cpp, bench/README.md). Each edit is
// checked whole, then done and announced to the list's observers once (include/glint/ListModel.h says what each
// ListChange means).
#include <glint/ListModel.h>

#include "widgets/data_model.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

DataType storedType(ListFieldType type);  // an image path is stored as text
std::string_view fieldTypeName(ListFieldType type);  // "number", "boolean", "text", "color", "image"
std::optional<ListFieldType> fieldTypeFromName(std::string_view name);
std::span<const std::string_view> fieldTypeNames();
// What a field holds when a row leaves it out: 0, false, empty text, a transparent colour.
DataValue defaultValue(ListFieldType type);

class DataList {
public:
    using Observer = std::function<void(const ListChange&)>;
    using ObserverId = std::uint64_t;

    // `cells`: the rows one after another, each its fields' values in field order, typed already (a <list>'s
    // default rows).
    DataList(std::string path, std::vector<ListField> fields, std::span<const DataValue> cells = {});

    const std::string& path() const { return path_; }
    const std::vector<ListField>& fields() const { return fields_; }
    std::optional<std::size_t> fieldIndex(std::string_view name) const;
    std::size_t size() const { return rows_.size(); }
    // Unchecked: row < size(), field < fields().size().
    const DataValue& value(std::size_t row, std::size_t field) const { return rows_[row][field]; }
    std::span<const DataValue> row(std::size_t row) const { return {rows_[row].get(), fields_.size()}; }

    // A checked read: the error names the row out of range or the unknown field.
    Result<DataValue> read(std::size_t row, std::string_view field) const;
    // The checked edits behind ListModel's; the errors name this list, the row and the field.
    Result<void> insert(std::size_t at, std::span<const ListFieldValue> values);
    Result<void> remove(std::size_t at, std::size_t count);
    Result<void> move(std::size_t from, std::size_t to);
    Result<void> set(std::size_t row, std::string_view field, DataValue value);
    Result<void> reset(std::span<const ListRow> rows);

    // What a reload of the markup declares: the same fields keep the rows there are (what the application put
    // there); other fields take `cells`, the markup's rows in field order, and observers hear a Reset.
    void declare(std::vector<ListField> fields, std::span<const DataValue> cells);

    ObserverId observe(Observer observer);
    void unobserve(ObserverId id);

private:
    Result<void> checkRow(std::size_t row) const;
    Result<std::size_t> checkField(std::size_t row, std::string_view name) const;
    Result<DataValue> typed(std::size_t row, std::size_t field, DataValue value) const;
    using Row = std::unique_ptr<DataValue[]>;
    // Row `row` made from `values`: each field given, the others' defaults.
    Result<Row> makeRow(std::size_t row, std::span<const ListFieldValue> values) const;
    void assignRows(std::span<const DataValue> cells);
    void notify(const ListChange& change);

    std::string path_;
    std::vector<ListField> fields_;
    std::vector<Row> rows_;  // each holds fields_.size() values
    struct Subscription {
        ObserverId id;
        Observer observer;
    };
    std::vector<Subscription> subscriptions_;
    ObserverId nextId_ = 1;
};

}  // namespace glint
