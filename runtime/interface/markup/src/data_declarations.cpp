#include "data_declarations.h"

#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"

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

DataDeclarations readData(std::span<const MarkupNode* const> dataElements, DiagnosticSink& sink) {
    DataDeclarations out;
    std::vector<DataDeclaration>& declarations = out.declared;
    std::set<std::string, std::less<>> declared;
    for (const MarkupNode* data : dataElements) {
        checkAttributes(*data, sink);
        checkNoText(*data, sink);
        for (const MarkupNode& value : data->children) {
            if (!value.isElement()) continue;
            if (value.name != "value") {
                sink.error(value.site, "<" + value.name + "> is not allowed in <data>; it holds <value> elements");
                continue;
            }
            checkAttributes(value, sink);
            checkNoText(value, sink);
            checkNoChildren(value, sink);
            // Each attribute is checked even when another is missing or wrong, so that one error does not hide
            // the next; a default is checked against a type only when the type is known.
            const MarkupAttribute* name = requireAttribute(value, "name", sink);
            const MarkupAttribute* type = requireAttribute(value, "type", sink);
            const bool validName = name && isDataPath(name->value);
            if (name && !validName) {
                reportInvalidValue(*name, "expected a data path (names joined by dots, such as player.volume)", sink);
            }
            const std::optional<std::size_t> typeIndex = type ? readEnum(*type, dataTypeNames(), sink) : std::nullopt;
            if (!typeIndex) {
                if (validName) out.misdeclared.insert(name->value);
                continue;
            }
            const auto dataType = static_cast<DataType>(*typeIndex);
            DataValue initial = zeroOf(dataType);
            if (const MarkupAttribute* fallback = value.attribute("default")) {
                std::optional<DataValue> parsed = parseDataValue(dataType, fallback->value);
                if (!parsed) {
                    reportInvalidValue(*fallback, expectedOf(dataType), sink);
                    if (validName) out.misdeclared.insert(name->value);
                    continue;
                }
                initial = std::move(*parsed);
            }
            if (!validName) continue;
            if (!declared.insert(name->value).second) {
                sink.error(name->valueSite, "data value '" + name->value + "' is declared twice");
                continue;
            }
            declarations.push_back({name->value, std::move(initial)});
        }
    }
    return out;
}

}  // namespace glint::markup
