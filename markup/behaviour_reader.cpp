#include "behaviour_reader.h"

#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"

#include <algorithm>

namespace glint::markup {

std::optional<StateOverrides> readState(const MarkupNode& element, std::optional<WidgetClass> kind,
                                        const PropertyReader& reader) {
    DiagnosticSink& sink = reader.sink;
    checkNoText(element, sink);
    checkNoChildren(element, sink);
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
        const auto read = reader.read(a, kind, "state", PropertyPlace::State);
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

std::optional<Transition> readTransition(const MarkupNode& element, std::optional<WidgetClass> kind,
                                         DiagnosticSink& sink) {
    checkAttributes(element, findElement("transition")->attributes, sink);
    checkNoText(element, sink);
    checkNoChildren(element, sink);
    const MarkupAttribute* property = requireAttribute(element, "property", sink);
    const MarkupAttribute* duration = requireAttribute(element, "duration", sink);
    if (!property || !duration) return std::nullopt;
    Transition transition;
    bool ok = true;
    transition.property = kind ? findProperty(*kind, property->value) : findPropertyByName(property->value);
    if (!transition.property) {
        const std::vector<std::string_view> names = kind ? propertyNames(*kind) : allPropertyNames();
        reportInvalidValue(*property,
                           "expected a property of " + (kind ? "<" + std::string(elementName(*kind)) + ">" : "a widget") +
                               didYouMean(property->value, names),
                           sink);
        ok = false;
    } else if (!isAnimatable(transition.property->type)) {
        sink.error(property->valueSite, "'" + property->value + "' cannot be animated: it has no values in between; "
                                                                 "numbers, angles, colours and lengths can");
        ok = false;
    }
    if (auto seconds = readDuration(*duration, sink)) {
        transition.durationSeconds = *seconds;
    } else {
        ok = false;
    }
    if (const MarkupAttribute* delay = element.attribute("delay")) {
        if (auto seconds = readDuration(*delay, sink)) {
            transition.delaySeconds = *seconds;
        } else {
            ok = false;
        }
    }
    transition.easing = *parseEasing("ease");
    if (const MarkupAttribute* easing = element.attribute("easing")) {
        if (auto curve = parseEasing(easing->value)) {
            transition.easing = *curve;
        } else {
            reportInvalidValue(*easing,
                               "expected linear, ease, ease-in, ease-out, ease-in-out or cubic-bezier(x1, y1, x2, y2) "
                               "with x1 and x2 from 0 to 1" +
                                   didYouMean(easing->value, easingNames()),
                               sink);
            ok = false;
        }
    }
    if (!ok) return std::nullopt;
    return transition;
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
