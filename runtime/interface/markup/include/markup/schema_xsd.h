#pragma once
// runtime/interface/markup/schema/glint.xsd, written from the element schema (schema.h) and the widget property table
// (runtime/interface/widgets/include/widgets/properties.h), so that what editors validate against is what the compiler reads. `glint schema`
// prints it; tests/markup/schema_test.cpp fails when the checked-in file differs.
#include <glint/WidgetType.h>

#include <string>

namespace glint::markup {

// With `pluginTypes` (glint schema --plugin), their elements follow the built-in widgets', so that an editor
// validates a plugin's attributes as it does the built-in ones.
std::string schemaXsd(const WidgetRegistry& pluginTypes = {});

}  // namespace glint::markup
