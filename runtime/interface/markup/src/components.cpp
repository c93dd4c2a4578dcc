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

bool isNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isNamePart(char c) { return isNameStart(c) || (c >= '0' && c <= '9'); }

// An argument as an operand of an expression: a binding's own expression in brackets, a number, boolean or
// colour as written, and anything else as a text literal.
std::string asOperand(const std::string& argument) {
    if (argument.size() > 2 && argument.front() == '{' && argument.back() == '}') {
        return "(" + argument.substr(1, argument.size() - 2) + ")";
    }
    if (parseNumber(argument) || parseBoolean(argument) || (argument.starts_with('#') && parseColor(argument))) return argument;
    std::string quoted = "'";
    for (const char c : argument) {
        if (c == '\\' || c == '\'') quoted += '\\';
        quoted += c;
    }
    return quoted + "'";
}

// The hole's expression with each name that is a parameter replaced by its argument as an operand. Names are
// read as the expression lexer reads them (joined by '.' and '-'); a path (a.b), a function (min(...)), text in
// quotes and a colour's digits are left alone.
std::string substituteInExpression(std::string_view expression, const Arguments& arguments) {
    std::string out;
    std::size_t at = 0;
    while (at < expression.size()) {
        const char c = expression[at];
        if (c == '\'' || c == '"') {
            std::size_t end = at + 1;
            while (end < expression.size() && expression[end] != c) end += expression[end] == '\\' ? 2 : 1;
            end = std::min(end + 1, expression.size());
            out.append(expression.substr(at, end - at));
            at = end;
            continue;
        }
        const bool afterWord = at > 0 && (isNamePart(expression[at - 1]) || expression[at - 1] == '#');
        if (!isNameStart(c) || afterWord) {
            out += c;
            ++at;
            continue;
        }
        std::size_t end = at;
        bool path = false;
        while (end < expression.size()) {
            if (isNamePart(expression[end])) {
                ++end;
            } else if ((expression[end] == '.' || expression[end] == '-') && end + 1 < expression.size() &&
                       isNameStart(expression[end + 1])) {
                path = path || expression[end] == '.';
                end += 2;
            } else {
                break;
            }
        }
        const std::string_view name = expression.substr(at, end - at);
        std::size_t next = end;
        while (next < expression.size() && expression[next] == ' ') ++next;
        const bool called = next < expression.size() && expression[next] == '(';
        const auto argument = path || called ? arguments.end() : arguments.find(name);
        if (argument != arguments.end()) {
            out += asOperand(argument->second.attribute->value);
        } else {
            out.append(name);
        }
        at = end;
    }
    return out;
}

// Replaces each {parameter} in `value` with its argument, and each parameter inside a longer {expression} with
// its argument as an operand; braces around anything else are left alone (they may be a binding), and so is
// "{{", a brace in text.
std::string substitute(const std::string& value, const Arguments& arguments) {
    std::string out;
    std::size_t at = 0;
    while (at < value.size()) {
        const std::size_t open = value.find('{', at);
        if (open == std::string::npos) break;
        out.append(value, at, open - at);
        if (open + 1 < value.size() && value[open + 1] == '{') {
            out += "{{";
            at = open + 2;
            continue;
        }
        const std::size_t close = value.find('}', open + 1);
        if (close == std::string::npos) {
            at = open;
            break;
        }
        const std::string_view inside = std::string_view(value).substr(open + 1, close - open - 1);
        const auto argument = arguments.find(inside);
        if (argument != arguments.end()) {
            out += argument->second.attribute->value;
        } else {
            out += "{" + substituteInExpression(inside, arguments) + "}";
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
