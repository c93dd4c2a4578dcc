#pragma once
// Widget properties by name. Markup attributes, styles, states and the C++ by-name API all read and write
// widgets through this one table, so a property parses, validates and applies the same way everywhere.
#include "widgets/widget.h"

#include <glint/WidgetType.h>

#include <glm/vec4.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace glint {

// Name: one markup name (runtime/interface/widgets/include/widgets/property_values.h isName), such as a handler; Names: a space-separated list of
// them (class="primary large"); Angle: radians, written with deg or rad; Duration: seconds (a float), written with
// ms or s, from minimum to maximum; Easing: an easing curve's text as widgets/easing.h parseEasing reads it.
enum class PropertyType { Boolean, Number, Length, Color, Enum, Text, Name, Names, Angle, Duration, Easing };

// What an element makes: a built-in kind, or a type registered from C++ (kind Custom, `custom` its definition).
struct WidgetClass {
    WidgetKind kind = WidgetKind::Stack;
    const WidgetType::Definition* custom = nullptr;

    WidgetClass(WidgetKind builtIn) : kind(builtIn) {}  // implicit: a built-in kind is a class
    explicit WidgetClass(const WidgetType::Definition& definition) : kind(WidgetKind::Custom), custom(&definition) {}
    bool operator==(const WidgetClass&) const = default;
};
WidgetClass classOf(const Widget& widget);

struct PropertyDescriptor {
    std::string_view name;
    PropertyType type;
    unsigned kinds;                             // bit mask of WidgetKind values that have this property
    float minimum = 0.0f, maximum = 0.0f;       // Number
    std::span<const std::string_view> names{};  // Enum
    std::string_view doc{};                     // one line, for the XSD's annotation
    void (*setter)(Widget&, const PropertyValue&) = nullptr;
    PropertyValue (*getter)(const Widget&) = nullptr;
    // A property a custom type declares: it applies to that type only and lives in Widget::customValues[slot].
    const WidgetType::Definition* owner = nullptr;
    std::size_t slot = 0;

    void set(Widget& widget, const PropertyValue& value) const;
    PropertyValue get(const Widget& widget) const;
    bool appliesTo(const WidgetClass& widgetClass) const;
};

const PropertyDescriptor* findProperty(const WidgetClass& widgetClass, std::string_view name);
// The built-in property of that name whatever the widget kind (names are unique in the table), for styles that
// select by class or id.
const PropertyDescriptor* findPropertyByName(std::string_view name);
// Every property of that name a widget of some class may have, for styles that select by class or id: the
// built-in one and each type's of `types` that declares it.
std::vector<const PropertyDescriptor*> propertiesNamed(std::string_view name, const WidgetRegistry& types);
// Every property name of the table and of `types`, for "did you mean".
std::vector<std::string_view> allPropertyNames(const WidgetRegistry& types);
// Every property name the class accepts, for "did you mean" and documentation.
std::vector<std::string_view> propertyNames(const WidgetClass& widgetClass);
// The names every widget takes, which a custom type's own properties may not reuse.
bool isCommonProperty(std::string_view name);

// The properties that shade a widget's lit surface: its material and the attributes that override or tint it.
bool shadesMaterial(const PropertyDescriptor& property);

// The built-in number properties measured in pixels: they take "48px" as "48", as lengths take "120px".
bool measuredInPixels(const PropertyDescriptor& property);

// Parses `text` strictly as a value of the property; on failure `error` says what was expected.
std::optional<PropertyValue> parsePropertyValue(const PropertyDescriptor& property, std::string_view text,
                                                std::string& error);

// A value as markup text that parsePropertyValue reads back to the same value.
std::string formatPropertyValue(const PropertyDescriptor& property, const PropertyValue& value);

// The element name of a widget class in markup ("button"), and back for the built-in kinds.
std::string_view elementName(const WidgetClass& widgetClass);
std::optional<WidgetKind> widgetKindFromElement(std::string_view element);
std::span<const std::string_view> widgetElementNames();

}  // namespace glint
