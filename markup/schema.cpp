#include "schema.h"

#include "widgets/properties.h"

#include <array>
#include <vector>

namespace glint::markup {
namespace {

constexpr std::array<std::string_view, 8> kUi = {"width",  "height", "background", "viewer-distance",
                                                 "output", "dither", "bloom",      "legibility-guard"};
constexpr std::array<std::string_view, 6> kLighting = {"source",  "exposure",    "tone-mapping",
                                                       "diffuse", "reflection-size", "specular-levels"};
constexpr std::array<std::string_view, 19> kMaterial = {
    "name",     "extends",    "albedo",    "specular",   "roughness", "metallic",   "att-diffuse", "att-reflection",
    "bump-map", "normal-map", "gloss-map", "bump-depth", "parallax",  "tint",       "ior",         "frost",
    "transmission", "anisotropy", "brush-angle"};
constexpr std::array<std::string_view, 1> kName = {"name"};
constexpr std::array<std::string_view, 1> kSrc = {"src"};
constexpr std::array<std::string_view, 3> kValue = {"name", "type", "default"};
constexpr std::array<std::string_view, 2> kParam = {"name", "default"};
constexpr std::array<std::string_view, 4> kTransition = {"property", "duration", "easing", "delay"};
// <style> and <state> take widget properties besides these (widgets/properties.h).
constexpr std::array<std::string_view, 1> kStyle = {"selector"};
constexpr std::span<const std::string_view> kNone{};

// Widget elements take their attributes from the property table (widgets/properties.h).
constexpr std::array kElements = {
    ElementSchema{"ui", kUi},           ElementSchema{"ui-fragment", kNone}, ElementSchema{"lighting", kLighting},
    ElementSchema{"materials", kNone},  ElementSchema{"material", kMaterial}, ElementSchema{"data", kNone},
    ElementSchema{"value", kValue},     ElementSchema{"style", kStyle},      ElementSchema{"component", kName},
    ElementSchema{"param", kParam},     ElementSchema{"slot", kNone},        ElementSchema{"include", kSrc},
    ElementSchema{"state", kName},      ElementSchema{"transition", kTransition},
};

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
