#include "components.h"

#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"

#include <algorithm>

namespace glint::markup {
namespace {

bool isParameterName(std::string_view name) { return isName(name) && name.find('.') == std::string_view::npos; }

struct Argument {
    const MarkupAttribute* attribute;  // where the value was written: the instance's argument or the default
};

using Arguments = std::map<std::string, Argument, std::less<>>;

// Replaces each {parameter} in `value`; braces around anything else are left alone (they may be a binding).
std::string substitute(const std::string& value, const Arguments& arguments) {
    std::string out;
    std::size_t at = 0;
    while (at < value.size()) {
        const std::size_t open = value.find('{', at);
        if (open == std::string::npos) break;
        const std::size_t close = value.find('}', open + 1);
        if (close == std::string::npos) break;
        const auto argument = arguments.find(std::string_view(value).substr(open + 1, close - open - 1));
        out.append(value, at, open - at);
        if (argument != arguments.end()) {
            out += argument->second.attribute->value;
        } else {
            out.append(value, open, close + 1 - open);
        }
        at = close + 1;
    }
    out.append(value, std::min(at, value.size()));
    return out;
}

class BodyCopier {
public:
    BodyCopier(const ComponentDefinition& component, const MarkupNode& instance, const Arguments& arguments)
        : component_(component), instance_(instance), arguments_(arguments) {}

    MarkupNode copy(const MarkupNode& node) {
        MarkupNode out;
        out.kind = node.kind;
        out.name = node.name;
        out.site = node.site;
        out.fromComponent = component_.name;
        out.instanceSite = instance_.site;
        for (const MarkupAttribute& a : node.attributes) {
            MarkupAttribute copied = a;
            copied.value = substitute(a.value, arguments_);
            // A value that is one whole parameter is the argument's text: point there, where the fix goes.
            if (a.value.size() > 2 && a.value.front() == '{' && a.value.back() == '}') {
                const auto argument = arguments_.find(std::string_view(a.value).substr(1, a.value.size() - 2));
                if (argument != arguments_.end()) {
                    copied.valueSite = argument->second.attribute->valueSite;
                    copied.fromArgument = true;
                }
            }
            out.attributes.push_back(std::move(copied));
        }
        for (const MarkupNode& child : node.children) {
            if (child.isElement() && child.name == "slot") {
                for (const MarkupNode& given : instance_.children) out.children.push_back(given);
                continue;
            }
            out.children.push_back(copy(child));
        }
        return out;
    }

private:
    const ComponentDefinition& component_;
    const MarkupNode& instance_;
    const Arguments& arguments_;
};

bool containsSlot(const MarkupNode& node, int& count) {
    for (const MarkupNode& child : node.children) {
        if (child.isElement() && child.name == "slot") ++count;
        containsSlot(child, count);
    }
    return count > 0;
}

}  // namespace

bool isComponentName(std::string_view name) {
    return !name.empty() && name.front() >= 'A' && name.front() <= 'Z' && isParameterName(name);
}

void ComponentLibrary::define(const MarkupNode& element, DiagnosticSink& sink) {
    checkAttributes(element, sink);
    checkNoText(element, sink);
    // A component with a missing or invalid name is not defined, but its parameters and the shape of its body
    // are still checked, so that one error does not hide the next.
    const MarkupAttribute* name = requireAttribute(element, "name", sink);
    const bool validName = name && isComponentName(name->value);
    if (name && !validName) {
        reportInvalidValue(*name, "expected a name that starts with a capital letter (Card, SettingRow), so that "
                                  "it cannot be mistaken for a built-in element",
                           sink);
    }
    const std::string described = validName ? "component <" + name->value + ">" : "a component";
    ComponentDefinition definition;
    if (validName) definition.name = name->value;
    definition.element = &element;
    for (const MarkupNode& child : element.children) {
        if (!child.isElement()) continue;
        if (child.name == "param") {
            checkAttributes(child, sink);
            checkNoText(child, sink);
            checkNoChildren(child, sink);
            const MarkupAttribute* parameter = requireAttribute(child, "name", sink);
            if (!parameter) continue;
            if (!isParameterName(parameter->value)) {
                reportInvalidValue(*parameter, "expected a name (a letter or '_', then letters, digits, '_' or '-')",
                                   sink);
                continue;
            }
            const bool duplicate = std::any_of(definition.parameters.begin(), definition.parameters.end(),
                                               [&](const ComponentParameter& p) { return p.name == parameter->value; });
            if (duplicate) {
                sink.error(parameter->valueSite, "parameter '" + parameter->value + "' is declared twice");
                continue;
            }
            definition.parameters.push_back({parameter->value, child.attribute("default")});
        } else if (definition.body) {
            sink.error(child.site, "a component has one root element; put <" + definition.body->name + "> and <" +
                                       child.name + "> in a <column>, <row> or <stack>");
        } else {
            definition.body = &child;
        }
    }
    if (!definition.body) {
        sink.error(element.site, described + " has no body; it needs one root element");
        return;
    }
    int slots = 0;
    if (definition.body->name == "slot") {
        sink.error(definition.body->site, "a component's root element cannot be <slot/>");
        return;
    }
    if (containsSlot(*definition.body, slots) && slots > 1) {
        sink.error(element.site, described + " has more than one <slot/>");
        return;
    }
    if (!validName) return;
    if (!components_.emplace(definition.name, definition).second) {
        sink.error(name->valueSite, "component <" + definition.name + "> is defined twice");
    }
}

const ComponentDefinition* ComponentLibrary::find(std::string_view name) const {
    const auto found = components_.find(name);
    return found == components_.end() ? nullptr : &found->second;
}

std::vector<std::string_view> ComponentLibrary::names() const {
    std::vector<std::string_view> out;
    for (const auto& entry : components_) out.push_back(entry.first);
    return out;
}

std::optional<MarkupNode> ComponentLibrary::instantiate(const MarkupNode& instance, DiagnosticSink& sink) const {
    const ComponentDefinition& component = *find(instance.name);
    bool ok = true;
    Arguments arguments;
    std::vector<std::string_view> parameterNames;
    for (const ComponentParameter& p : component.parameters) parameterNames.push_back(p.name);
    for (const MarkupAttribute& a : instance.attributes) {
        if (std::find(parameterNames.begin(), parameterNames.end(), a.name) == parameterNames.end()) {
            sink.error(a.nameSite, "unknown attribute '" + a.name + "' on <" + instance.name + ">" +
                                       didYouMean(a.name, parameterNames));
            ok = false;
            continue;
        }
        arguments[a.name] = {&a};
    }
    for (const ComponentParameter& p : component.parameters) {
        if (arguments.count(p.name)) continue;
        if (p.fallback) {
            arguments[p.name] = {p.fallback};
        } else {
            sink.error(instance.site, "missing required attribute '" + p.name + "' on <" + instance.name + ">");
            ok = false;
        }
    }
    checkNoText(instance, sink);
    int slots = 0;
    const bool hasChildren = std::any_of(instance.children.begin(), instance.children.end(),
                                         [](const MarkupNode& c) { return c.isElement(); });
    if (hasChildren && !containsSlot(*component.body, slots)) {
        sink.error(instance.site, "<" + instance.name + "> takes no child elements: its component has no <slot/>");
        ok = false;
    }
    if (!ok) return std::nullopt;
    return BodyCopier(component, instance, arguments).copy(*component.body);
}

}  // namespace glint::markup
