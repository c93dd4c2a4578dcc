#pragma once
// A value of a UI's data model: what a <value> in <data> holds, and what each field of a <list> row holds.
#include <glm/vec4.hpp>

#include <string>
#include <variant>

namespace glint {

// A number, a boolean, text, or a colour (sRGB with alpha, 0..1). Ui::setData takes any integer or
// floating-point number for a number (19 or 19.5).
using UiDataValue = std::variant<double, bool, std::string, glm::vec4>;

}  // namespace glint
