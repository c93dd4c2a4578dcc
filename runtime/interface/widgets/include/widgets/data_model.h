#pragma once
// The data a UI shows and edits: typed values by dotted path ("player.volume"), with observers told of every
// change, and lists of rows (widgets/data_list.h). Markup declares both (<data>); bindings connect them to widget
// properties (runtime/interface/widgets/include/widgets/bindings.h).
// The model outlives a reload of the markup, so what the user set survives an edit of the file.
#include <glint/DataValue.h>

#include <glm/vec4.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace glint {

enum class DataType { Number, Boolean, Text, Color };
// In DataType order; a colour is sRGB with alpha, as colour properties hold it.
using DataValue = UiDataValue;

class DataList;
struct ListField;

DataType typeOf(const DataValue& value);
std::string_view dataTypeName(DataType type);  // "number", "boolean", "text", "color"
std::optional<DataType> dataTypeFromName(std::string_view name);
std::span<const std::string_view> dataTypeNames();
// Strict, as attribute values are: "0.5", "true", any text, "#ff8800".
std::optional<DataValue> parseDataValue(DataType type, std::string_view text);

class DataModel {
public:
    using Observer = std::function<void(const DataValue&)>;
    using ObserverId = std::uint64_t;

    // Declares `path` holding `initial`. A path already declared with the same type keeps its value (what a
    // reload relies on); one declared with another type takes `initial`, and its observers hear of it.
    void declare(const std::string& path, DataValue initial);
    bool has(std::string_view path) const;
    const DataValue* find(std::string_view path) const;
    std::vector<std::string> paths() const;

    // Sets a declared value and tells its observers; false, changing nothing, for an undeclared path or a value
    // of another type. Setting the value a path already holds tells nobody, so two-way bindings settle at once.
    bool set(std::string_view path, DataValue value);

    // `observer` hears each change of `path` from now on; the path need not be declared yet.
    ObserverId observe(std::string path, Observer observer);
    void unobserve(ObserverId id);

    // Declares the list `path` with `fields` and the rows `cells` (each row's values in field order), or, for a
    // list already declared, hands both to DataList::declare, which keeps the rows when the fields are the same.
    // A list stays where it is for the model's life, so a DataList& stays valid.
    DataList& declareList(const std::string& path, std::vector<ListField> fields, std::span<const DataValue> cells);
    DataList* findList(std::string_view path) const;
    std::vector<std::string> listPaths() const;

    DataModel();
    ~DataModel();
    DataModel(const DataModel&) = delete;
    DataModel& operator=(const DataModel&) = delete;

private:
    void notify(const std::string& path, const DataValue& value);

    std::map<std::string, DataValue, std::less<>> values_;
    std::map<std::string, std::unique_ptr<DataList>, std::less<>> lists_;
    struct Subscription {
        ObserverId id;
        std::string path;
        Observer observer;
    };
    std::vector<Subscription> subscriptions_;
    ObserverId nextId_ = 1;
};

}  // namespace glint
