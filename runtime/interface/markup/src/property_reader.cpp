#include "property_reader.h"

#include "binding_compiler.h"
#include "widgets/custom_widget_type.h"
#include "widgets/property_values.h"

#include <algorithm>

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

bool PropertyReader::settableHere(const MarkupAttribute& a, std::string_view where, PropertyPlace place) const {
    const char* why = forbidden(a.name, place);
    if (why) sink.error(a.nameSite, "'" + a.name + "' cannot be set in <" + std::string(where) + ">: " + why);
    return why == nullptr;
}

void PropertyReader::refuseBinding(const MarkupAttribute& a, std::string_view where) const {
    sink.error(a.valueSite, "bindings are not allowed in <" + std::string(where) + ">; bind the widget's own attribute");
}

std::optional<PropertyValue> PropertyReader::valueFor(const PropertyDescriptor& property, const MarkupAttribute& a,
                                                     std::string& expected) const {
    expected.clear();
    std::optional<PropertyValue> value = parsePropertyValue(property, a.value, expected);
    if (!value) return std::nullopt;
    if (property.name == "material" && !behaviour.materials.find(a.value)) {
        expected.clear();
        sink.unresolved(Severity::Error, a.valueSite,
                        "unknown material '" + a.value + "'" + didYouMean(a.value, behaviour.materials.names()),
                        "material '" + a.value + "'");
        return std::nullopt;
    }
    return value;
}

std::optional<std::variant<PropertySetting, BindingRequest>> PropertyReader::read(const MarkupAttribute& a,
                                                                                  const WidgetClass& kind,
                                                                                  std::string_view where,
                                                                                  PropertyPlace place) const {
    const PropertyDescriptor* property = findProperty(kind, a.name);
    if (!property) {
        std::vector<std::string_view> names = propertyNames(kind);
        if (place == PropertyPlace::Style) names.push_back("selector");
        if (place == PropertyPlace::State) names.push_back("name");
        std::string message = "unknown attribute '" + a.name + "' on <" + std::string(where) + ">";
        if (place != PropertyPlace::Widget && !propertiesNamed(a.name, behaviour.widgetTypes).empty()) {
            message = "<" + std::string(elementName(kind)) + "> has no property '" + a.name + "'";
        }
        sink.error(a.nameSite, message + didYouMean(a.name, names));
        return std::nullopt;
    }
    if (!settableHere(a, where, place)) return std::nullopt;
    if (holdsBinding(a, *property)) {
        if (place != PropertyPlace::Widget) {
            refuseBinding(a, where);
            return std::nullopt;
        }
        return BindingRequest{property, &a};
    }
    std::string expected;
    std::optional<PropertyValue> value = valueFor(*property, a, expected);
    if (!value) {
        if (!expected.empty()) {
            sink.error(a.valueSite, "invalid value '" + a.value + "' for '" + a.name + "': " + expected);
        }
        return std::nullopt;
    }
    return PropertySetting{property, std::move(*value), &a};
}

std::vector<PropertySetting> PropertyReader::readForAnyClass(const MarkupAttribute& a, std::string_view where,
                                                             PropertyPlace place) const {
    const std::vector<const PropertyDescriptor*> candidates = propertiesNamed(a.name, behaviour.widgetTypes);
    if (candidates.empty()) {
        std::vector<std::string_view> names = allPropertyNames(behaviour.widgetTypes);
        names.push_back(place == PropertyPlace::Style ? "selector" : "name");
        sink.error(a.nameSite, "unknown attribute '" + a.name + "' on <" + std::string(where) + ">" + didYouMean(a.name, names));
        return {};
    }
    if (!settableHere(a, where, place)) return {};
    if (std::any_of(candidates.begin(), candidates.end(), [&](const PropertyDescriptor* p) { return holdsBinding(a, *p); })) {
        refuseBinding(a, where);
        return {};
    }
    std::vector<PropertySetting> settings;
    std::vector<std::pair<const PropertyDescriptor*, std::string>> refused;  // by a property, and why
    for (const PropertyDescriptor* property : candidates) {
        std::string expected;
        std::optional<PropertyValue> value = valueFor(*property, a, expected);
        if (value) {
            settings.push_back({property, std::move(*value), &a});
        } else if (expected.empty()) {
            return {};  // names no material: reported
        } else {
            refused.emplace_back(property, expected);
        }
    }
    if (settings.empty()) {
        sink.error(a.valueSite, "invalid value '" + a.value + "' for '" + a.name + "': " + refused.front().second);
        return {};
    }
    for (const auto& [property, expected] : refused) {
        if (!property->owner) continue;  // a built-in name, which the author may not have meant
        sink.warning(a.valueSite, "'" + a.value + "' is not a value of <" + property->owner->element + ">'s '" +
                                      a.name + "' (" + expected + "): this style leaves it alone on <" +
                                      property->owner->element + ">");
    }
    return settings;
}

}  // namespace glint::markup
