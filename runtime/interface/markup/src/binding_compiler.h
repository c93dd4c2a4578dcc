#pragma once
// An attribute value with braces, compiled for the property it sets (widgets/expression.h), every problem
// reported at its own column inside the value: an undeclared name at the name, a type error at its operator.
#include "binding_names.h"
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "widgets/expression.h"
#include "widgets/properties.h"

#include <optional>

namespace glint::markup {

// Whether the attribute's value is to be read as a binding for `property`: in a text property any brace counts
// (it interpolates), elsewhere a '{'.
bool holdsBinding(const MarkupAttribute& attribute, const PropertyDescriptor& property);

// The compiled value, of a type `property` can show; nothing after reporting why not. A property the user
// edits (`twoWay`) binds one plain data path, which the edits are written back to.
std::optional<Expression> compileBinding(const MarkupAttribute& attribute, const PropertyDescriptor& property,
                                         std::string_view element, bool twoWay, const BindingNames& names,
                                         DiagnosticSink& sink);

// The place of the byte at `offset` of the attribute's value (entities replaced), in the file's own text.
Site siteInValue(const MarkupAttribute& attribute, std::size_t offset);

}  // namespace glint::markup
