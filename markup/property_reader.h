#pragma once
// Reads one widget property from an attribute, for a widget element, a <style> or a <state>: every value goes
// through the property table (widgets/properties.h), and a whole-value {data.path} is a binding.
#include "diagnostic_sink.h"
#include "markup_node.h"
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
    std::string path;
    const MarkupAttribute* attribute = nullptr;
};

// "{player.volume}" -> "player.volume"; nothing for a value that is not one whole binding.
std::optional<std::string> bindingPath(std::string_view value);

struct PropertyReader {
    const UiBehaviour& behaviour;  // its materials resolve material names
    DiagnosticSink& sink;

    // `kind` is the widget's class when it is known (a widget, its state, a style that names an element); a style
    // selecting by class or id takes any property of the table. Returns a setting or a binding; nothing after
    // reporting the problem.
    std::optional<std::variant<PropertySetting, BindingRequest>> read(const MarkupAttribute& attribute,
                                                                     std::optional<WidgetClass> kind,
                                                                     std::string_view where,
                                                                     PropertyPlace place) const;
};

}  // namespace glint::markup
