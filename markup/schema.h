#pragma once
// The elements of Glint markup and the attributes each accepts (docs/markup.md, markup/schema/glint.xsd).
#include <span>
#include <string_view>

namespace glint::markup {

struct ElementSchema {
    std::string_view name;
    std::span<const std::string_view> attributes;
};

const ElementSchema* findElement(std::string_view name);
std::span<const std::string_view> elementNames();

}  // namespace glint::markup
