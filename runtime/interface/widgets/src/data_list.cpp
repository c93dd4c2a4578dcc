#include "widgets/data_list.h"

#include "widgets/property_values.h"

#include <algorithm>
#include <array>

namespace glint {
namespace {

constexpr std::array<std::string_view, 5> kFieldTypeNames = {"number", "boolean", "text", "color", "image"};

std::string rowsHeld(std::size_t rows) { return rows == 1 ? "1 row" : std::to_string(rows) + " rows"; }

}  // namespace

DataType storedType(ListFieldType type) {
    switch (type) {
        case ListFieldType::Number: return DataType::Number;
        case ListFieldType::Boolean: return DataType::Boolean;
        case ListFieldType::Text:
        case ListFieldType::Image: return DataType::Text;
        case ListFieldType::Color: return DataType::Color;
    }
    return DataType::Text;
}

std::string_view fieldTypeName(ListFieldType type) { return kFieldTypeNames[static_cast<std::size_t>(type)]; }

std::optional<ListFieldType> fieldTypeFromName(std::string_view name) {
    for (std::size_t i = 0; i < kFieldTypeNames.size(); ++i) {
        if (kFieldTypeNames[i] == name) return static_cast<ListFieldType>(i);
    }
    return std::nullopt;
}

std::span<const std::string_view> fieldTypeNames() { return kFieldTypeNames; }

DataValue defaultValue(ListFieldType type) {
    switch (storedType(type)) {
        case DataType::Number: return 0.0;
        case DataType::Boolean: return false;
        case DataType::Text: return std::string();
        case DataType::Color: return glm::vec4(0.0f);
    }
    return 0.0;
}

DataList::DataList(std::string path, std::vector<ListField> fields, std::span<const DataValue> cells)
    : path_(std::move(path)), fields_(std::move(fields)) {
    assignRows(cells);
}

void DataList::assignRows(std::span<const DataValue> cells) {
    const std::size_t width = fields_.size();
    rows_.clear();
    if (width == 0) return;
    rows_.reserve(cells.size() / width);
    for (std::size_t first = 0; first + width <= cells.size(); first += width) {
        Row row(new DataValue[width]);
        std::copy(cells.begin() + static_cast<std::ptrdiff_t>(first),
                  cells.begin() + static_cast<std::ptrdiff_t>(first + width), row.get());
        rows_.push_back(std::move(row));
    }
}

std::optional<std::size_t> DataList::fieldIndex(std::string_view name) const {
    for (std::size_t i = 0; i < fields_.size(); ++i) {
        if (fields_[i].name == name) return i;
    }
    return std::nullopt;
}

Result<void> DataList::checkRow(std::size_t row) const {
    if (row < rows_.size()) return {};
    return Error{"row " + std::to_string(row) + " is out of range (it holds " + rowsHeld(rows_.size()) + ")"}.in(
        "list '" + path_ + "'");
}

Result<std::size_t> DataList::checkField(std::size_t row, std::string_view name) const {
    if (const std::optional<std::size_t> field = fieldIndex(name)) return *field;
    std::vector<std::string_view> names;
    for (const ListField& f : fields_) names.push_back(f.name);
    return Error{"no field '" + std::string(name) + "'" + didYouMean(name, names)}.in("list '" + path_ + "' row " +
                                                                                      std::to_string(row));
}

Result<DataValue> DataList::read(std::size_t row, std::string_view name) const {
    if (Result<void> checked = checkRow(row); !checked) return checked.failure();
    const Result<std::size_t> field = checkField(row, name);
    if (!field) return field.failure();
    return value(row, field.value());
}

Result<DataValue> DataList::typed(std::size_t row, std::size_t field, DataValue value) const {
    const DataType type = storedType(fields_[field].type);
    if (typeOf(value) == type) return value;
    return Error{"field '" + fields_[field].name + "' is " + std::string(fieldTypeName(fields_[field].type)) +
                 "; the value given is " + std::string(dataTypeName(typeOf(value)))}
        .in("list '" + path_ + "' row " + std::to_string(row));
}

Result<DataList::Row> DataList::makeRow(std::size_t row, std::span<const ListFieldValue> values) const {
    Row cells(new DataValue[fields_.size()]);
    for (std::size_t field = 0; field < fields_.size(); ++field) cells[field] = defaultValue(fields_[field].type);
    for (const ListFieldValue& given : values) {
        const Result<std::size_t> field = checkField(row, given.field);
        if (!field) return field.failure();
        Result<DataValue> value = typed(row, field.value(), given.value);
        if (!value) return value.failure();
        cells[field.value()] = std::move(value.value());
    }
    return cells;
}

Result<void> DataList::insert(std::size_t at, std::span<const ListFieldValue> values) {
    if (at > rows_.size()) {
        return Error{"cannot insert before row " + std::to_string(at) + " (it holds " + rowsHeld(rows_.size()) + ")"}
            .in("list '" + path_ + "'");
    }
    Result<Row> row = makeRow(at, values);
    if (!row) return row.failure();
    rows_.insert(rows_.begin() + static_cast<std::ptrdiff_t>(at), std::move(row.value()));
    notify({ListChange::Kind::Inserted, at, 1, 0, 0});
    return {};
}

Result<void> DataList::remove(std::size_t at, std::size_t count) {
    if (count == 0) return {};
    if (at >= rows_.size() || count > rows_.size() - at) {
        return Error{"rows " + std::to_string(at) + " to " + std::to_string(at + count - 1) +
                     " are out of range (it holds " + rowsHeld(rows_.size()) + ")"}
            .in("list '" + path_ + "'");
    }
    const auto first = rows_.begin() + static_cast<std::ptrdiff_t>(at);
    rows_.erase(first, first + static_cast<std::ptrdiff_t>(count));
    notify({ListChange::Kind::Removed, at, count, 0, 0});
    return {};
}

Result<void> DataList::move(std::size_t from, std::size_t to) {
    if (Result<void> checked = checkRow(from); !checked) return checked;
    if (Result<void> checked = checkRow(to); !checked) return checked;
    if (from == to) return {};
    const auto rowAt = [&](std::size_t row) { return rows_.begin() + static_cast<std::ptrdiff_t>(row); };
    if (from < to) {
        std::rotate(rowAt(from), rowAt(from + 1), rowAt(to + 1));
    } else {
        std::rotate(rowAt(to), rowAt(from), rowAt(from + 1));
    }
    notify({ListChange::Kind::Moved, from, 1, to, 0});
    return {};
}

Result<void> DataList::set(std::size_t row, std::string_view fieldName, DataValue value) {
    if (Result<void> checked = checkRow(row); !checked) return checked;
    const Result<std::size_t> field = checkField(row, fieldName);
    if (!field) return field.failure();
    Result<DataValue> checked = typed(row, field.value(), std::move(value));
    if (!checked) return checked.failure();
    DataValue& cell = rows_[row][field.value()];
    if (cell == checked.value()) return {};
    cell = std::move(checked.value());
    notify({ListChange::Kind::Changed, row, 1, 0, field.value()});
    return {};
}

Result<void> DataList::reset(std::span<const ListRow> rows) {
    std::vector<Row> made;
    made.reserve(rows.size());
    for (std::size_t row = 0; row < rows.size(); ++row) {
        Result<Row> cells = makeRow(row, rows[row]);
        if (!cells) return cells.failure();
        made.push_back(std::move(cells.value()));
    }
    rows_ = std::move(made);
    notify({ListChange::Kind::Reset, 0, rows_.size(), 0, 0});
    return {};
}

void DataList::declare(std::vector<ListField> fields, std::span<const DataValue> cells) {
    if (fields == fields_) return;
    fields_ = std::move(fields);
    assignRows(cells);
    notify({ListChange::Kind::Reset, 0, rows_.size(), 0, 0});
}

DataList::ObserverId DataList::observe(Observer observer) {
    const ObserverId id = nextId_++;
    subscriptions_.push_back({id, std::move(observer)});
    return id;
}

void DataList::unobserve(ObserverId id) {
    std::erase_if(subscriptions_, [&](const Subscription& s) { return s.id == id; });
}

void DataList::notify(const ListChange& change) {
    // An observer may observe, unobserve or edit in turn: call a snapshot of the current subscribers.
    std::vector<Observer> observers;
    observers.reserve(subscriptions_.size());
    for (const Subscription& s : subscriptions_) observers.push_back(s.observer);
    for (const Observer& observer : observers) observer(change);
}

}  // namespace glint
