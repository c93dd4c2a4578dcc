#include "widgets/data_model.h"

#include "widgets/data_list.h"

#include "widgets/property_values.h"

#include <algorithm>
#include <array>

namespace glint {
namespace {

constexpr std::array<std::string_view, 4> kTypeNames = {"number", "boolean", "text", "color"};

}  // namespace

DataType typeOf(const DataValue& value) { return static_cast<DataType>(value.index()); }

std::string_view dataTypeName(DataType type) { return kTypeNames[static_cast<std::size_t>(type)]; }

std::optional<DataType> dataTypeFromName(std::string_view name) {
    for (std::size_t i = 0; i < kTypeNames.size(); ++i) {
        if (kTypeNames[i] == name) return static_cast<DataType>(i);
    }
    return std::nullopt;
}

std::span<const std::string_view> dataTypeNames() { return kTypeNames; }

std::optional<DataValue> parseDataValue(DataType type, std::string_view text) {
    switch (type) {
        case DataType::Number:
            if (auto number = parseNumber(text)) return static_cast<double>(*number);
            return std::nullopt;
        case DataType::Boolean:
            if (auto boolean = parseBoolean(text)) return *boolean;
            return std::nullopt;
        case DataType::Text: return std::string(text);
        case DataType::Color:
            if (auto color = parseColor(text)) return *color;
            return std::nullopt;
    }
    return std::nullopt;
}

DataModel::DataModel() = default;
DataModel::~DataModel() = default;

void DataModel::declare(const std::string& path, DataValue initial) {
    const auto found = values_.find(path);
    if (found == values_.end()) {
        values_.emplace(path, std::move(initial));
        return;
    }
    if (found->second.index() == initial.index()) return;
    found->second = std::move(initial);
    notify(path, found->second);
}

bool DataModel::has(std::string_view path) const { return values_.find(path) != values_.end(); }

const DataValue* DataModel::find(std::string_view path) const {
    const auto found = values_.find(path);
    return found == values_.end() ? nullptr : &found->second;
}

std::vector<std::string> DataModel::paths() const {
    std::vector<std::string> out;
    for (const auto& entry : values_) out.push_back(entry.first);
    return out;
}

bool DataModel::set(std::string_view path, DataValue value) {
    const auto found = values_.find(path);
    if (found == values_.end() || found->second.index() != value.index()) return false;
    if (found->second == value) return true;
    found->second = std::move(value);
    notify(found->first, found->second);
    return true;
}

DataList& DataModel::declareList(const std::string& path, std::vector<ListField> fields, std::span<const DataValue> cells) {
    const auto found = lists_.find(path);
    if (found != lists_.end()) {
        found->second->declare(std::move(fields), cells);
        return *found->second;
    }
    return *lists_.emplace(path, std::make_unique<DataList>(path, std::move(fields), cells)).first->second;
}

DataList* DataModel::findList(std::string_view path) const {
    const auto found = lists_.find(path);
    return found == lists_.end() ? nullptr : found->second.get();
}

std::vector<std::string> DataModel::listPaths() const {
    std::vector<std::string> out;
    for (const auto& entry : lists_) out.push_back(entry.first);
    return out;
}

DataModel::ObserverId DataModel::observe(std::string path, Observer observer) {
    const ObserverId id = nextId_++;
    subscriptions_.push_back({id, std::move(path), std::move(observer)});
    return id;
}

void DataModel::unobserve(ObserverId id) {
    std::erase_if(subscriptions_, [&](const Subscription& s) { return s.id == id; });
}

void DataModel::notify(const std::string& path, const DataValue& value) {
    // An observer may observe, unobserve or set in turn: call a snapshot of the current subscribers, and pass a
    // copy of the value, which a nested set may replace.
    std::vector<Observer> observers;
    for (const Subscription& s : subscriptions_) {
        if (s.path == path) observers.push_back(s.observer);
    }
    const DataValue current = value;
    for (const Observer& observer : observers) observer(current);
}

}  // namespace glint
