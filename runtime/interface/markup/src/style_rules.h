#pragma once
// <style selector="..." PROPERTY="VALUE"...>: properties, states and transitions for every widget the selector
// matches. Selectors are an element name, .class and #id, compounded (button.primary) and listed with commas.
// Specificity is CSS's: ids beat classes beat element names, the later rule wins a tie, and the widget's own
// attributes beat every style.
#include "behaviour_reader.h"
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "property_reader.h"
#include "unchecked_uses.h"

#include <optional>
#include <string>
#include <vector>

namespace glint::markup {

struct Selector {
    std::optional<WidgetClass> element;
    std::vector<std::string> classes;
    std::string id;

    // (ids, classes, elements) as one number: each count stays far below 100.
    int specificity() const { return (id.empty() ? 0 : 10000) + 100 * static_cast<int>(classes.size()) + (element ? 1 : 0); }
    bool matches(const WidgetClass& widgetClass, std::string_view widgetId, std::string_view widgetClasses) const;
};

struct StyleRule {
    Selector selector;
    std::string selectorText;
    Site site;
    std::size_t order = 0;
    std::vector<PropertySetting> settings;
    std::vector<StateOverrides> states;
    std::vector<Transition> transitions;
    mutable bool matched = false;
};

// Parses "button.primary, #play"; nothing, with `error` saying why, when it is not a selector list. Element names
// are the built-in ones and those of `widgetTypes`; `unknownElement` is set to a name that is none of them, nor
// near one, when that is why.
std::optional<std::vector<Selector>> parseSelectors(std::string_view text, const WidgetRegistry& widgetTypes,
                                                    std::string& error, std::string* unknownElement = nullptr);

class StyleSheet {
public:
    // A style whose selector names an unknown element a failed import would have provided is counted in
    // `unchecked` and read no further.
    void add(const MarkupNode& style, const PropertyReader& reader, UncheckedUses& unchecked);
    // The rules that match, weakest first: applying them in this order leaves the strongest value.
    std::vector<const StyleRule*> matching(const WidgetClass& widgetClass, std::string_view id, std::string_view classes) const;
    // A rule that matches nothing is probably a misspelt class or id: the warning suggests the nearest class or
    // id that `root`'s widgets have.
    void warnUnmatched(const Widget& root, DiagnosticSink& sink) const;

private:
    // The rule `style` makes for one selector of its list (one with no element reads as a class style).
    static StyleRule readRule(const MarkupNode& style, const Selector& selector, const PropertyReader& reader);

    std::vector<StyleRule> rules_;
};

}  // namespace glint::markup
