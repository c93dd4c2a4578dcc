#include "schema.h"

#include "widgets/properties.h"

#include <array>
#include <vector>

namespace glint::markup {
namespace {

constexpr std::array<std::string_view, 4> kUi = {"width", "height", "background", "viewer-distance"};
constexpr std::array<std::string_view, 6> kLighting = {"source",  "exposure",    "tone-mapping",
                                                       "diffuse", "reflection-size", "specular-levels"};
// Widget elements take their attributes from the property table (widgets/properties.h).
constexpr std::array kElements = {ElementSchema{"ui", kUi}, ElementSchema{"lighting", kLighting}};

const std::vector<std::string_view> kElementNames = [] {
    std::vector<std::string_view> names;
    for (const ElementSchema& element : kElements) names.push_back(element.name);
    for (std::string_view widget : widgetElementNames()) names.push_back(widget);
    return names;
}();

}  // namespace

const ElementSchema* findElement(std::string_view name) {
    for (const ElementSchema& element : kElements) {
        if (element.name == name) return &element;
    }
    return nullptr;
}

std::span<const std::string_view> elementNames() { return kElementNames; }

}  // namespace glint::markup
