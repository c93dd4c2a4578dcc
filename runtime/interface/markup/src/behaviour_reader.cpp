#include "behaviour_reader.h"

#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"

#include <algorithm>

namespace glint::markup {

std::optional<StateOverrides> readState(const MarkupNode& element, std::optional<WidgetClass> kind,
                                        const PropertyReader& reader, std::vector<const MarkupNode*>* animations) {
    DiagnosticSink& sink = reader.sink;
    checkNoText(element, sink);
    for (const MarkupNode& child : element.children) {
        if (!child.isElement()) continue;
        if (child.name != "animation") {
            sink.error(child.site, "<state> holds only <animation> elements, not <" + child.name + ">");
        } else if (!animations) {
            sink.error(child.site, "an <animation> runs in a widget's own <state>, not a style's: a style reaches "
                                   "widgets whose properties differ");
        } else {
            animations->push_back(&child);
        }
    }
    const MarkupAttribute* name = requireAttribute(element, "name", sink);
    StateOverrides state;
    bool ok = name != nullptr;
    if (name) {
        const std::optional<std::size_t> index = readEnum(*name, interactionStateNames(), sink);
        if (index) {
            state.state = static_cast<InteractionState>(*index);
        } else {
            ok = false;
        }
    }
    for (const MarkupAttribute& a : element.attributes) {
        if (a.name == "name") continue;
        if (!kind) {
            const std::vector<PropertySetting> settings = reader.readForAnyClass(a, "state", PropertyPlace::State);
            ok = ok && !settings.empty();
            for (const PropertySetting& setting : settings) state.overrides.push_back({setting.property, setting.value});
            continue;
        }
        const auto read = reader.read(a, *kind, "state", PropertyPlace::State);
        if (!read) {
            ok = false;
            continue;
        }
        const PropertySetting& setting = std::get<PropertySetting>(*read);
        state.overrides.push_back({setting.property, setting.value});
    }
    if (!ok) return std::nullopt;
    return state;
}

std::vector<Transition> readTransition(const MarkupNode& element, std::optional<WidgetClass> kind,
                                       const WidgetRegistry& types, DiagnosticSink& sink) {
    checkAttributes(element, sink);
    checkNoText(element, sink);
    checkNoChildren(element, sink);
    // Every attribute is checked even when a required one is missing, so that one error does not hide the next.
    const MarkupAttribute* property = requireAttribute(element, "property", sink);
    const MarkupAttribute* duration = requireAttribute(element, "duration", sink);
    Transition transition;
    bool ok = property && duration;
    // Inside a class or id style: the property of that name of whichever class a widget it reaches is.
    std::vector<const PropertyDescriptor*> properties;
    if (property && kind) {
        if (const PropertyDescriptor* own = findProperty(*kind, property->value)) properties.push_back(own);
    } else if (property) {
        properties = propertiesNamed(property->value, types);
    }
    const bool named = !properties.empty();
    std::erase_if(properties, [](const PropertyDescriptor* p) { return !isAnimatable(p->type); });
    if (property && properties.empty()) {
        if (named) {
            sink.error(property->valueSite, "'" + property->value + "' cannot be animated: it has no values in between; "
                                                                     "numbers, angles, colours and lengths can");
        } else {
            const std::vector<std::string_view> names = kind ? propertyNames(*kind) : allPropertyNames(types);
            reportInvalidValue(*property,
                               "expected a property of " + (kind ? "<" + std::string(elementName(*kind)) + ">" : "a widget") +
                                   didYouMean(property->value, names),
                               sink);
        }
        ok = false;
    }
    // The duration and delay read within their rows' range (schema.cpp).
    const ElementSchema& schema = *findElement("transition");
    const auto readSeconds = [&](const MarkupAttribute& attribute, double& seconds) {
        const std::optional<AttributeValue> value = readAttribute(*findAttribute(schema, attribute.name), attribute, sink);
        if (value) seconds = std::get<double>(*value);
        ok = ok && value;
    };
    if (duration) readSeconds(*duration, transition.durationSeconds);
    if (const MarkupAttribute* delay = element.attribute("delay")) readSeconds(*delay, transition.delaySeconds);
    transition.easing = *parseEasing("ease");
    if (const MarkupAttribute* easing = element.attribute("easing")) {
        if (const std::optional<Easing> curve = readEasing(*easing, sink)) {
            transition.easing = *curve;
        } else {
            ok = false;
        }
    }
    if (!ok) return {};
    std::vector<Transition> transitions;
    for (const PropertyDescriptor* animated : properties) {
        transition.property = animated;
        transitions.push_back(transition);
    }
    return transitions;
}

void mergeStates(std::vector<StateOverrides>& into, const std::vector<StateOverrides>& later) {
    for (const StateOverrides& state : later) {
        auto same = std::find_if(into.begin(), into.end(), [&](const StateOverrides& s) { return s.state == state.state; });
        if (same == into.end()) {
            into.push_back(state);
            continue;
        }
        for (const PropertyOverride& o : state.overrides) {
            auto existing = std::find_if(same->overrides.begin(), same->overrides.end(),
                                         [&](const PropertyOverride& e) { return e.property == o.property; });
            if (existing != same->overrides.end()) {
                existing->value = o.value;
            } else {
                same->overrides.push_back(o);
            }
        }
    }
}

void mergeTransitions(std::vector<Transition>& into, const std::vector<Transition>& later) {
    for (const Transition& transition : later) {
        auto same = std::find_if(into.begin(), into.end(),
                                 [&](const Transition& t) { return t.property == transition.property; });
        if (same != into.end()) {
            *same = transition;
        } else {
            into.push_back(transition);
        }
    }
}

}  // namespace glint::markup
