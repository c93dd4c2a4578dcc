#include "schema.h"

#include <array>

namespace glint::markup {
namespace {

constexpr std::array<std::string_view, 4> kUi = {"width", "height", "background", "viewer-distance"};
constexpr std::array<std::string_view, 6> kLighting = {"source",  "exposure",    "tone-mapping",
                                                       "diffuse", "reflection-size", "specular-levels"};
constexpr std::array<std::string_view, 15> kContainer = {
    "id", "width", "height", "padding", "spacing", "align", "visible", "enabled", "opacity",
    "material", "corner-radius", "bevel", "bevel-width", "curvature", "tint"};
constexpr std::array<std::string_view, 12> kButton = {
    "id", "width", "height", "material", "corner-radius", "bevel", "bevel-width", "curvature",
    "visible", "enabled", "opacity", "tint"};
constexpr std::array<std::string_view, 4> kSpacer = {"id", "width", "height", "visible"};

constexpr std::array kElements = {
    ElementSchema{"ui", kUi},          ElementSchema{"lighting", kLighting}, ElementSchema{"column", kContainer},
    ElementSchema{"row", kContainer},  ElementSchema{"stack", kContainer},   ElementSchema{"button", kButton},
    ElementSchema{"spacer", kSpacer},
};

constexpr std::array<std::string_view, kElements.size()> kElementNames = [] {
    std::array<std::string_view, kElements.size()> names{};
    for (std::size_t i = 0; i < kElements.size(); ++i) names[i] = kElements[i].name;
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
