#pragma once
// Every element of Glint markup and the attributes it takes, described once. The compiler checks and reads the
// attributes of the elements that are not widgets through these rows (readAttribute), `glint schema` writes
// runtime/interface/markup/schema/glint.xsd from them (schema_xsd.h), and the tests hold docs/markup.md's attribute tables to them.
// Widget elements take their attributes from the property table (runtime/interface/widgets/include/widgets/properties.h).
#include <glm/vec4.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace glint::markup {

// How an attribute's value reads (docs/markup.md, Values). The first kinds are read by readAttribute; the others
// are text that the element's reader checks, since what they name (a file, a material, data) is its to resolve.
enum class AttributeKind {
    Boolean,
    Number,       // decimal, minimum..maximum
    Pixels,       // pixels, minimum..maximum, bare or with px
    WholePixels,  // whole pixels, minimum..maximum, bare or with px
    Color,
    Enum,         // one of `names`
    Angle,        // a number with deg or rad, kept in radians
    Duration,     // a number with ms or s, minimum..maximum seconds
    Text,
    Name,           // a letter or '_', then letters, digits, '_', '-', '.' (materials, parameters)
    ComponentName,  // a name that starts with a capital letter
    DataPath,       // names joined by dots
    Path,           // a file, relative to the file that names it
    Source,         // an environment source (docs/capture.md)
    Selector,       // a style selector
    Property,       // a widget property's name
    Easing,
    DataValue,  // a value of the <value>'s type
};

struct AttributeSchema {
    std::string_view name;
    AttributeKind kind = AttributeKind::Text;
    float minimum = 0.0f, maximum = 0.0f;       // Number, Pixels, WholePixels, Duration
    std::span<const std::string_view> names{};  // Enum
    std::string_view fallback{};                // the default as markup writes it; empty when there is none to write
    std::string_view doc{};                     // one line, for the XSD's annotation
    bool required = false;
};

struct ElementSchema {
    std::string_view name;
    std::span<const AttributeSchema> attributes;
    // What it may hold: any element (widgets, definitions, component instances; `open`), the elements `children`
    // names, or nothing.
    bool open = false;
    std::span<const std::string_view> children{};
    // <style> and <state> also take widget properties, checked against the property table.
    bool takesWidgetProperties = false;
    // A <list>'s <item> takes one attribute per field of its list, checked against the list's <field>s.
    bool takesFieldValues = false;
};

// The elements that are not widgets, in the order the XSD and docs/markup.md present them.
std::span<const ElementSchema> elementSchemas();
const ElementSchema* findElement(std::string_view name);
const AttributeSchema* findAttribute(const ElementSchema& element, std::string_view name);
// The attribute names of `element`, for "did you mean".
std::span<const std::string_view> attributeNames(const ElementSchema& element);
// Every element name, widget or not, for "did you mean".
std::span<const std::string_view> elementNames();
// Whether `name` is one of elementNames(): a widget type registered under it would never be reached, so an element
// added to the schema or to the widgets is reserved with no list to keep.
bool isBuiltInElement(std::string_view name);
// The elements a widget that is not a container may hold.
std::span<const std::string_view> behaviourElements();

// A value readAttribute read: Boolean bool, Number and Pixels float, WholePixels int, Color sRGB glm::vec4 with
// alpha, Enum the index of the name, Angle radians (float), Duration seconds (double), the text kinds std::string.
using AttributeValue = std::variant<bool, float, int, glm::vec4, std::size_t, double, std::string>;

}  // namespace glint::markup
