#pragma once
// The non-widget elements of Glint markup and their attributes (docs/markup.md, markup/schema/glint.xsd);
// widget elements take theirs from the property table in widgets/properties.h.
#include <span>
#include <string_view>

namespace glint::markup {

struct ElementSchema {
    std::string_view name;
    std::span<const std::string_view> attributes;
};

const ElementSchema* findElement(std::string_view name);
// Every element name, widget or not, for "did you mean".
std::span<const std::string_view> elementNames();

}  // namespace glint::markup
