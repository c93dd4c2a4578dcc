#pragma once
// <component name="Card">: a reusable piece of markup. Parameters are declared with <param name default/>
// (no default makes a parameter required) and written {name} in the body's attribute values; an instance is an
// element named after the component, <Card title="Audio"/>, whose attributes are the arguments. The body's
// <slot/>, if it has one, is where the instance's own child elements go.
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glint::markup {

// Capitalised, so that a component can never be mistaken for (or shadow) a built-in element.
bool isComponentName(std::string_view name);

struct ComponentParameter {
    std::string name;
    const MarkupAttribute* fallback = nullptr;  // the default; null for a required parameter
};

struct ComponentDefinition {
    std::string name;
    const MarkupNode* element = nullptr;
    std::vector<ComponentParameter> parameters;
    const MarkupNode* body = nullptr;  // the one root element
};

class ComponentLibrary {
public:
    void define(const MarkupNode& element, DiagnosticSink& sink);
    const ComponentDefinition* find(std::string_view name) const;
    std::vector<std::string_view> names() const;

    // A copy of the component's body with the instance's arguments in place of the {parameters} and the
    // instance's children in place of <slot/>; nothing, after reporting why, when the arguments are wrong.
    std::optional<MarkupNode> instantiate(const MarkupNode& instance, DiagnosticSink& sink) const;

private:
    std::map<std::string, ComponentDefinition, std::less<>> components_;
};

}  // namespace glint::markup
