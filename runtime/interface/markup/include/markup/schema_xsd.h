#pragma once
// runtime/interface/markup/schema/glint.xsd, written from the element schema (schema.h) and the widget property table
// (runtime/interface/widgets/include/widgets/properties.h), so that what editors validate against is what the compiler reads. `glint schema`
// prints it; tests/markup/schema_test.cpp fails when the checked-in file differs.
#include <string>

namespace glint::markup {

std::string schemaXsd();

}  // namespace glint::markup
