#pragma once
// <animation> inside a widget, with its <keyframe>s: what property moves, through which values, for how long and
// how often (widgets/animations.h), and the data that starts and stops it.
#include "binding_names.h"
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "widgets/animations.h"

#include <optional>

namespace glint::markup {

// The animation of a property of `kind`; nothing after reporting every problem (an unknown or unanimatable
// property, a from, to or keyframe value the property does not take, a bad repeat, direction or easing, keyframes
// at the same place). `names` resolves the data a bound `running` reads.
std::optional<Animation> readAnimation(const MarkupNode& element, const WidgetClass& kind, const BindingNames& names,
                                       DiagnosticSink& sink);

}  // namespace glint::markup
