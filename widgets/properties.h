#pragma once
// Widget properties by name. Markup attributes, styles, states and the C++ by-name API all read and write
// widgets through this one table, so a property parses, validates and applies the same way everywhere.
#include "widget.h"

#include <glm/vec4.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace glint {

// Name: one markup name (widgets/property_values.h isName), such as a handler; Names: a space-separated list of
// them (class="primary large"); Angle: radians, written with deg or rad.
enum class PropertyType { Boolean, Number, Length, Color, Enum, Text, Name, Names, Angle };

// A property's value: Color is sRGB with alpha; Enum holds the index into the descriptor's names.
using PropertyValue = std::variant<bool, float, Length, glm::vec4, std::size_t, std::string>;

struct PropertyDescriptor {
    std::string_view name;
    PropertyType type;
    unsigned kinds;                             // bit mask of WidgetKind values that have this property
    float minimum = 0.0f, maximum = 0.0f;       // Number
    std::span<const std::string_view> names{};  // Enum
    void (*set)(Widget&, const PropertyValue&) = nullptr;
    PropertyValue (*get)(const Widget&) = nullptr;

    bool appliesTo(WidgetKind kind) const { return (kinds & (1u << static_cast<unsigned>(kind))) != 0; }
};

const PropertyDescriptor* findProperty(WidgetKind kind, std::string_view name);
// The property of that name whatever the widget kind (names are unique in the table), for styles and states.
const PropertyDescriptor* findPropertyByName(std::string_view name);
std::vector<std::string_view> allPropertyNames();
// Every property name the kind accepts, for "did you mean" and documentation.
std::vector<std::string_view> propertyNames(WidgetKind kind);

// Parses `text` strictly as a value of the property; on failure `error` says what was expected.
std::optional<PropertyValue> parsePropertyValue(const PropertyDescriptor& property, std::string_view text,
                                                std::string& error);

// A value as markup text that parsePropertyValue reads back to the same value.
std::string formatPropertyValue(const PropertyDescriptor& property, const PropertyValue& value);

// The element name of a widget kind in markup ("button"), and back.
std::string_view elementName(WidgetKind kind);
std::optional<WidgetKind> widgetKindFromElement(std::string_view element);
std::span<const std::string_view> widgetElementNames();

}  // namespace glint
