#pragma once
// <state> and <transition>, inside a widget or a <style>: what an interaction state overrides, and how a
// property moves to a new value.
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "property_reader.h"
#include "widgets/widget_states.h"

#include <optional>

namespace glint::markup {

// `kind` is known inside a widget or a style that names an element; a class or id style takes the property of
// that name of any class, built in or among `types` (PropertyReader::readForAnyClass): one transition each.
// Nothing, or no transition, after reporting the problem. A widget's own state may hold <animation>s, which run
// while it is on: they go into `animations` for the caller to read (a style's state passes null and they are
// reported, since a style reaches widgets of several kinds).
std::optional<StateOverrides> readState(const MarkupNode& element, std::optional<WidgetClass> kind,
                                        const PropertyReader& reader,
                                        std::vector<const MarkupNode*>* animations = nullptr);
std::vector<Transition> readTransition(const MarkupNode& element, std::optional<WidgetClass> kind,
                                       const WidgetRegistry& types, DiagnosticSink& sink);

// Later lists win: a state's overrides merge into the same state's earlier ones property by property, and a
// transition replaces an earlier one of the same property.
void mergeStates(std::vector<StateOverrides>& into, const std::vector<StateOverrides>& later);
void mergeTransitions(std::vector<Transition>& into, const std::vector<Transition>& later);

}  // namespace glint::markup
