#include "property_reader.h"

#include "data_declarations.h"
#include "widgets/property_values.h"

namespace glint::markup {
namespace {

// What a style or state may not set, and why: identity and handlers belong to one widget, and a state that
// changed `enabled` or `checked` would turn itself off.
const char* forbidden(std::string_view property, PropertyPlace place) {
    if (place == PropertyPlace::Widget) return nullptr;
    if (property == "id") return "an id names one widget";
    if (property == "class") return "classes are what styles select by";
    if (place == PropertyPlace::State) {
        if (property == "enabled") return "it turns the disabled state on and off";
        if (property == "checked") return "it turns the checked state on and off";
        if (property == "on-click" || property == "on-change") return "handlers do not change with state";
    }
    return nullptr;
}

}  // namespace

std::optional<std::string> bindingPath(std::string_view value) {
    if (value.size() < 3 || value.front() != '{' || value.back() != '}') return std::nullopt;
    const std::string_view path = value.substr(1, value.size() - 2);
    if (!isDataPath(path)) return std::nullopt;
    return std::string(path);
}

std::optional<std::variant<PropertySetting, BindingRequest>> PropertyReader::read(const MarkupAttribute& a,
                                                                                  std::optional<WidgetClass> kind,
                                                                                  std::string_view where,
                                                                                  PropertyPlace place) const {
    const PropertyDescriptor* property = kind ? findProperty(*kind, a.name) : findPropertyByName(a.name);
    if (!property) {
        std::vector<std::string_view> names = kind ? propertyNames(*kind) : allPropertyNames();
        if (place == PropertyPlace::Style) names.push_back("selector");
        if (place == PropertyPlace::State) names.push_back("name");
        std::string message = "unknown attribute '" + a.name + "' on <" + std::string(where) + ">";
        if (kind && place != PropertyPlace::Widget && findPropertyByName(a.name)) {
            message = "<" + std::string(elementName(*kind)) + "> has no property '" + a.name + "'";
        }
        sink.error(a.nameSite, message + didYouMean(a.name, names));
        return std::nullopt;
    }
    if (const char* why = forbidden(property->name, place)) {
        sink.error(a.nameSite, "'" + a.name + "' cannot be set in <" + std::string(where) + ">: " + why);
        return std::nullopt;
    }
    if (std::optional<std::string> path = bindingPath(a.value)) {
        if (place != PropertyPlace::Widget) {
            sink.error(a.valueSite, "bindings are not allowed in <" + std::string(where) +
                                        ">; bind the widget's own attribute");
            return std::nullopt;
        }
        return BindingRequest{property, std::move(*path), &a};
    }
    std::string expected;
    std::optional<PropertyValue> value = parsePropertyValue(*property, a.value, expected);
    if (!value) {
        sink.error(a.valueSite, "invalid value '" + a.value + "' for '" + a.name + "': " + expected);
        return std::nullopt;
    }
    if (property->name == "material" && !behaviour.material(a.value)) {
        std::vector<std::string_view> names = builtinMaterialNames();
        for (const auto& entry : behaviour.materials) names.push_back(entry.first);
        sink.error(a.valueSite, "unknown material '" + a.value + "'" + didYouMean(a.value, names));
        return std::nullopt;
    }
    return PropertySetting{property, std::move(*value), &a};
}

}  // namespace glint::markup
