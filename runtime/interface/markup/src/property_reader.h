#pragma once
// Reads one widget property from an attribute, for a widget element, a <style> or a <state>: every value goes
// through the property table (runtime/interface/widgets/include/widgets/properties.h), and a value with braces is a binding
// (binding_compiler.h).
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "widgets/properties.h"
#include "widgets/ui_behaviour.h"

#include <map>
#include <optional>
#include <string>

namespace glint::markup {

enum class PropertyPlace { Widget, Style, State };

struct PropertySetting {
    const PropertyDescriptor* property = nullptr;
    PropertyValue value;
    const MarkupAttribute* attribute = nullptr;
};

struct BindingRequest {
    const PropertyDescriptor* property = nullptr;
    const MarkupAttribute* attribute = nullptr;  // its value, compiled when the widget is built
};

struct PropertyReader {
    const UiBehaviour& behaviour;  // its materials resolve material names
    DiagnosticSink& sink;

    // For a widget, its state or a style that names an element: the property of `kind`. Returns a setting or a
    // binding; nothing after reporting the problem.
    std::optional<std::variant<PropertySetting, BindingRequest>> read(const MarkupAttribute& attribute, const WidgetClass& kind,
                                                                     std::string_view where, PropertyPlace place) const;

    // For a style that selects by class or id, or a state inside one: a setting for each property of that name a
    // widget may have (the built-in one and each registered type's, runtime/interface/widgets/include/widgets/properties.h propertiesNamed), each
    // applied to the widgets it appliesTo. A value that none of them takes is an error; one that a registered
    // type's property does not take while others do is a warning naming the type. Empty after an error.
    std::vector<PropertySetting> readForAnyClass(const MarkupAttribute& attribute, std::string_view where,
                                                 PropertyPlace place) const;

private:
    // False, after reporting why, for what a style or state may not set (an id, classes, a handler in a state).
    bool settableHere(const MarkupAttribute& attribute, std::string_view where, PropertyPlace place) const;
    void refuseBinding(const MarkupAttribute& attribute, std::string_view where) const;
    // The value of `attribute` for `property`, or why it cannot be one (`expected` empty when it names no
    // material, the error already reported).
    std::optional<PropertyValue> valueFor(const PropertyDescriptor& property, const MarkupAttribute& attribute,
                                          std::string& expected) const;
};

}  // namespace glint::markup
