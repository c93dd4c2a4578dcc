#include "data_declarations.h"

#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"

#include <algorithm>
#include <set>

namespace glint::markup {
namespace {

DataValue zeroOf(DataType type) {
    switch (type) {
        case DataType::Number: return 0.0;
        case DataType::Boolean: return false;
        case DataType::Text: return std::string();
        case DataType::Color: return glm::vec4(0.0f);
    }
    return 0.0;
}

std::string expectedOf(DataType type) {
    switch (type) {
        case DataType::Number: return "expected a number";
        case DataType::Boolean: return "expected true or false";
        case DataType::Text: return "expected text";
        case DataType::Color: return "expected a colour (#rgb, #rrggbb, #rrggbbaa or a name)";
    }
    return "expected a value";
}

}  // namespace

bool isDataPath(std::string_view path) {
    if (path.empty() || path.back() == '.') return false;
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t dot = std::min(path.find('.', start), path.size());
        const std::string_view part = path.substr(start, dot - start);
        if (!isName(part) || part.find('.') != std::string_view::npos) return false;
        start = dot + 1;
    }
    return true;
}

namespace {

class DataReader {
public:
    DataReader(DataDeclarations& out, DiagnosticSink& sink) : out_(out), sink_(sink) {}

    void readValue(const MarkupNode& value) {
        checkAttributes(value, sink_);
        checkNoText(value, sink_);
        checkNoChildren(value, sink_);
        // Each attribute is checked even when another is missing or wrong, so that one error does not hide
        // the next; a default is checked against a type only when the type is known.
        const MarkupAttribute* name = requireAttribute(value, "name", sink_);
        const MarkupAttribute* type = requireAttribute(value, "type", sink_);
        const bool validName = checkPath(name);
        const std::optional<std::size_t> typeIndex = type ? readEnum(*type, dataTypeNames(), sink_) : std::nullopt;
        if (!typeIndex) {
            if (validName) out_.misdeclared.insert(name->value);
            return;
        }
        const auto dataType = static_cast<DataType>(*typeIndex);
        DataValue initial = zeroOf(dataType);
        if (const MarkupAttribute* fallback = value.attribute("default")) {
            std::optional<DataValue> parsed = parseDataValue(dataType, fallback->value);
            if (!parsed) {
                reportInvalidValue(*fallback, expectedOf(dataType), sink_);
                if (validName) out_.misdeclared.insert(name->value);
                return;
            }
            initial = std::move(*parsed);
        }
        if (validName && claim(*name)) out_.declared.push_back({name->value, std::move(initial)});
    }

    // <list name="..."> holds its <field>s and then, optionally, default rows as <item>s.
    void readList(const MarkupNode& list) {
        checkAttributes(list, sink_);
        checkNoText(list, sink_);
        const MarkupAttribute* name = requireAttribute(list, "name", sink_);
        const bool validName = checkPath(name);
        std::vector<ListField> fields;
        bool fieldsValid = true;
        std::vector<const MarkupNode*> items;
        for (const MarkupNode& child : list.children) {
            if (!child.isElement()) continue;
            if (child.name == "field") {
                if (!items.empty()) sink_.error(child.site, "<field> elements come before the list's <item>s");
                std::optional<ListField> field = readField(child, fields);
                if (field) fields.push_back(std::move(*field));
                fieldsValid = fieldsValid && field;
            } else if (child.name == "item") {
                items.push_back(&child);
            } else {
                sink_.error(child.site, "<" + child.name + "> is not allowed in <list>; it holds <field> and <item> elements");
            }
        }
        if (fields.empty() && fieldsValid) {
            sink_.error(list.site, "<list> declares no fields; give it <field name=\"...\" type=\"...\"/> elements");
            fieldsValid = false;
        }
        std::vector<DataValue> cells;
        for (const MarkupNode* item : items) readItem(*item, fields, fieldsValid, cells);
        if (!validName) return;
        if (!fieldsValid) {
            out_.misdeclared.insert(name->value);
            return;
        }
        if (claim(*name)) out_.lists.push_back({name->value, std::move(fields), std::move(cells)});
    }

private:
    bool checkPath(const MarkupAttribute* name) {
        if (!name) return false;
        if (isDataPath(name->value)) return true;
        reportInvalidValue(*name, "expected a data path (names joined by dots, such as player.volume)", sink_);
        return false;
    }

    bool claim(const MarkupAttribute& name) {
        if (declared_.insert(name.value).second) return true;
        sink_.error(name.valueSite, "data '" + name.value + "' is declared twice");
        return false;
    }

    std::optional<ListField> readField(const MarkupNode& field, const std::vector<ListField>& before) {
        checkAttributes(field, sink_);
        checkNoText(field, sink_);
        checkNoChildren(field, sink_);
        const MarkupAttribute* name = requireAttribute(field, "name", sink_);
        const MarkupAttribute* type = requireAttribute(field, "type", sink_);
        bool valid = name != nullptr;
        if (name && (!isName(name->value) || name->value.find('.') != std::string::npos)) {
            reportInvalidValue(*name, "expected a field name (a letter or '_', then letters, digits, '_' or '-')", sink_);
            valid = false;
        } else if (name && name->value == "index") {
            sink_.error(name->valueSite, "a field cannot be called 'index': {item.index} is the row's number");
            valid = false;
        } else if (name && std::any_of(before.begin(), before.end(), [&](const ListField& f) { return f.name == name->value; })) {
            sink_.error(name->valueSite, "field '" + name->value + "' is declared twice");
            valid = false;
        }
        const std::optional<std::size_t> typeIndex = type ? readEnum(*type, fieldTypeNames(), sink_) : std::nullopt;
        if (!valid || !typeIndex) return std::nullopt;
        return ListField{name->value, static_cast<ListFieldType>(*typeIndex)};
    }

    // One row: each attribute names a field and gives its value as a <value default> would; the fields it leaves
    // out take their type's default. `fieldsValid` false: the fields are not all known, so a name is checked
    // only against those that are.
    void readItem(const MarkupNode& item, const std::vector<ListField>& fields, bool fieldsValid,
                  std::vector<DataValue>& cells) {
        checkNoText(item, sink_);
        checkNoChildren(item, sink_);
        std::vector<DataValue> row;
        for (const ListField& field : fields) row.push_back(defaultValue(field.type));
        for (const MarkupAttribute& a : item.attributes) {
            const auto field = std::find_if(fields.begin(), fields.end(), [&](const ListField& f) { return f.name == a.name; });
            if (field == fields.end()) {
                if (!fieldsValid) continue;
                std::vector<std::string_view> names;
                for (const ListField& f : fields) names.push_back(f.name);
                const std::string hint = didYouMean(a.name, names);
                sink_.error(a.nameSite, "unknown field '" + a.name + "' on <item>" +
                                            (hint.empty() ? "; the list's fields are " + listOfNames(names) : hint));
                continue;
            }
            const DataType type = storedType(field->type);
            std::optional<DataValue> parsed = parseDataValue(type, a.value);
            if (!parsed) {
                reportInvalidValue(a, expectedOf(type), sink_);
                continue;
            }
            row[static_cast<std::size_t>(field - fields.begin())] = std::move(*parsed);
        }
        cells.insert(cells.end(), std::make_move_iterator(row.begin()), std::make_move_iterator(row.end()));
    }

    DataDeclarations& out_;
    DiagnosticSink& sink_;
    std::set<std::string, std::less<>> declared_;  // values and lists share one set of paths
};

}  // namespace

DataDeclarations readData(std::span<const MarkupNode* const> dataElements, DiagnosticSink& sink) {
    DataDeclarations out;
    DataReader reader(out, sink);
    for (const MarkupNode* data : dataElements) {
        checkAttributes(*data, sink);
        checkNoText(*data, sink);
        for (const MarkupNode& child : data->children) {
            if (!child.isElement()) continue;
            if (child.name == "value") {
                reader.readValue(child);
            } else if (child.name == "list") {
                reader.readList(child);
            } else {
                sink.error(child.site, "<" + child.name + "> is not allowed in <data>; it holds <value> and <list> elements");
            }
        }
    }
    return out;
}

}  // namespace glint::markup
