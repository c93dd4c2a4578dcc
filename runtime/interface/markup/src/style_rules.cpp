#include "style_rules.h"

#include "element_checks.h"
#include "widgets/property_values.h"

#include <algorithm>
#include <set>

namespace glint::markup {
namespace {

bool isSelectorNameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
}

bool hasClass(std::string_view classes, std::string_view name) {
    std::size_t at = 0;
    while (at <= classes.size()) {
        const std::size_t end = std::min(classes.find(' ', at), classes.size());
        if (classes.substr(at, end - at) == name) return true;
        at = end + 1;
    }
    return false;
}

std::optional<Selector> parseSelector(std::string_view text, const WidgetRegistry& widgetTypes, std::string& error,
                                      std::string* unknownElement) {
    Selector selector;
    std::size_t at = 0;
    auto readName = [&]() {
        const std::size_t start = at;
        while (at < text.size() && isSelectorNameChar(text[at])) ++at;
        return text.substr(start, at - start);
    };
    if (at < text.size() && isSelectorNameChar(text[at])) {
        const std::string_view name = readName();
        if (const std::optional<WidgetKind> kind = widgetKindFromElement(name)) {
            selector.element = *kind;
        } else if (const WidgetType* type = widgetTypes.find(name)) {
            selector.element = WidgetClass(*type->definition());
        } else {
            std::vector<std::string_view> names(widgetElementNames().begin(), widgetElementNames().end());
            for (const WidgetType& custom : widgetTypes.types()) names.push_back(custom.element());
            const std::string suggestion = didYouMean(name, names, "'", "'");
            error = "'" + std::string(name) + "' is not a widget element" + suggestion;
            if (unknownElement && suggestion.empty()) *unknownElement = name;
            return std::nullopt;
        }
    }
    while (at < text.size()) {
        const char sigil = text[at++];
        const std::string_view name = readName();
        if ((sigil != '.' && sigil != '#') || name.empty() || !isName(name)) {
            error = "expected an element name, .class or #id";
            return std::nullopt;
        }
        if (sigil == '.') {
            selector.classes.emplace_back(name);
        } else if (!selector.id.empty()) {
            error = "a selector names at most one #id";
            return std::nullopt;
        } else {
            selector.id = name;
        }
    }
    if (!selector.element && selector.classes.empty() && selector.id.empty()) {
        error = "expected an element name, .class or #id";
        return std::nullopt;
    }
    return selector;
}

}  // namespace

bool Selector::matches(const WidgetClass& widgetClass, std::string_view widgetId, std::string_view widgetClasses) const {
    if (element && *element != widgetClass) return false;
    if (!id.empty() && id != widgetId) return false;
    return std::all_of(classes.begin(), classes.end(), [&](const std::string& c) { return hasClass(widgetClasses, c); });
}

std::optional<std::vector<Selector>> parseSelectors(std::string_view text, const WidgetRegistry& widgetTypes,
                                                    std::string& error, std::string* unknownElement) {
    std::vector<Selector> selectors;
    std::size_t at = 0;
    while (true) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        std::string_view part = text.substr(at, comma - at);
        while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
        while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
        // A style matches each widget by what the widget itself is: where it stands is not a selector's to say.
        if (part.find_first_of(" \t\n>+~") != std::string_view::npos) {
            error = "'" + std::string(part) + "' selects by where a widget stands, which styles do not: a selector "
                    "names one widget's element, .class and #id; give those widgets a class of their own";
            return std::nullopt;
        }
        std::optional<Selector> selector = parseSelector(part, widgetTypes, error, unknownElement);
        if (!selector) return std::nullopt;
        selectors.push_back(std::move(*selector));
        if (comma == text.size()) break;
        at = comma + 1;
    }
    return selectors;
}

void StyleSheet::add(const MarkupNode& style, const PropertyReader& reader, UncheckedUses& unchecked) {
    DiagnosticSink& sink = reader.sink;
    checkNoText(style, sink);
    const MarkupAttribute* selectorAttribute = requireAttribute(style, "selector", sink);
    std::string error, unknownElement;
    std::optional<std::vector<Selector>> selectors;
    if (selectorAttribute) {
        selectors = parseSelectors(selectorAttribute->value, reader.behaviour.widgetTypes, error, &unknownElement);
    }
    if (!selectors && !unknownElement.empty() && unchecked.take(unknownElement)) return;
    if (selectorAttribute && !selectors) reportInvalidValue(*selectorAttribute, error, sink);
    if (!selectors) {
        // The style applies to nothing, but what it sets is still read, as a class style's would be, so that one
        // error does not hide the next.
        readRule(style, Selector{}, reader);
        return;
    }
    for (const Selector& selector : *selectors) {
        StyleRule rule = readRule(style, selector, reader);
        rule.selectorText = selectorAttribute->value;
        rule.site = selectorAttribute->valueSite;
        rule.order = rules_.size();
        rules_.push_back(std::move(rule));
    }
}

StyleRule StyleSheet::readRule(const MarkupNode& style, const Selector& selector, const PropertyReader& reader) {
    DiagnosticSink& sink = reader.sink;
    StyleRule rule;
    rule.selector = selector;
    for (const MarkupAttribute& a : style.attributes) {
        if (a.name == "selector") continue;
        if (!selector.element) {
            for (PropertySetting& setting : reader.readForAnyClass(a, "style", PropertyPlace::Style)) {
                rule.settings.push_back(std::move(setting));
            }
        } else if (auto read = reader.read(a, *selector.element, "style", PropertyPlace::Style)) {
            rule.settings.push_back(std::get<PropertySetting>(*read));
        }
    }
    for (const MarkupNode& child : style.children) {
        if (!child.isElement()) continue;
        if (child.name == "state") {
            if (auto state = readState(child, selector.element, reader)) mergeStates(rule.states, {*state});
        } else if (child.name == "transition") {
            mergeTransitions(rule.transitions, readTransition(child, selector.element, reader.behaviour.widgetTypes, sink));
        } else {
            sink.error(child.site, "<" + child.name + "> is not allowed in <style>; it holds <state> and "
                                                      "<transition> elements");
        }
    }
    return rule;
}

std::vector<const StyleRule*> StyleSheet::matching(const WidgetClass& widgetClass, std::string_view id,
                                                  std::string_view classes) const {
    std::vector<const StyleRule*> out;
    for (const StyleRule& rule : rules_) {
        if (!rule.selector.matches(widgetClass, id, classes)) continue;
        rule.matched = true;
        out.push_back(&rule);
    }
    std::stable_sort(out.begin(), out.end(), [](const StyleRule* a, const StyleRule* b) {
        return a->selector.specificity() < b->selector.specificity();
    });
    return out;
}

namespace {

void collectNames(const Widget& widget, std::set<std::string, std::less<>>& ids,
                  std::set<std::string, std::less<>>& classes) {
    if (!widget.id.empty()) ids.insert(widget.id);
    std::string_view list = widget.styleClasses;
    while (!list.empty()) {
        const std::size_t space = std::min(list.find(' '), list.size());
        if (space > 0) classes.emplace(list.substr(0, space));
        list.remove_prefix(std::min(space + 1, list.size()));
    }
    for (const auto& child : widget.children) collectNames(*child, ids, classes);
}

// "; did you mean '.primary'?" for the first class or id of `selector` that no widget has and one nearly is.
std::string nearestName(const Selector& selector, const std::set<std::string, std::less<>>& ids,
                        const std::set<std::string, std::less<>>& classes) {
    const std::vector<std::string_view> classNames(classes.begin(), classes.end());
    for (const std::string& c : selector.classes) {
        if (classes.count(c)) continue;
        if (const std::string hint = didYouMean(c, classNames, "'.", "'"); !hint.empty()) return hint;
    }
    if (!selector.id.empty() && !ids.count(selector.id)) {
        const std::vector<std::string_view> idNames(ids.begin(), ids.end());
        return didYouMean(selector.id, idNames, "'#", "'");
    }
    return {};
}

}  // namespace

void StyleSheet::warnUnmatched(const Widget& root, DiagnosticSink& sink) const {
    std::set<std::string, std::less<>> ids, classes;
    collectNames(root, ids, classes);
    // The selectors of one list share a site: the list is unused only when none of them matched.
    for (const StyleRule& rule : rules_) {
        const bool listMatched = std::any_of(rules_.begin(), rules_.end(), [&](const StyleRule& other) {
            return other.matched && other.site.file == rule.site.file && other.site.offset == rule.site.offset;
        });
        if (!listMatched) {
            sink.unresolved(Severity::Warning, rule.site,
                            "style '" + rule.selectorText + "' matches no widget" + nearestName(rule.selector, ids, classes),
                            "what style '" + rule.selectorText + "' matches");
        }
    }
}

}  // namespace glint::markup
