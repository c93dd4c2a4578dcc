#include "schema.h"

#include "widgets/data_list.h"
#include "widgets/data_model.h"
#include "widgets/properties.h"
#include "widgets/widget_states.h"

#include <glint/Ui.h>

#include <algorithm>
#include <array>
#include <vector>

namespace glint::markup {
namespace {

using Kind = AttributeKind;

constexpr std::string_view kOutputs[] = {"rgb888", "rgb565"};
constexpr std::string_view kScalePolicies[] = {"device", "fit", "none"};  // ScalePolicy's order
constexpr std::string_view kToneMaps[] = {"highlight", "aces", "reinhard", "clamp"};
constexpr std::string_view kDiffuseMethods[] = {"convolution", "sh9", "approx"};

// A <lighting> bound shared with Lighting::Builder (glint/Ui.h), as the float range a number reads within.
constexpr float low(IntRange range) { return static_cast<float>(range.minimum); }
constexpr float high(IntRange range) { return static_cast<float>(range.maximum); }

const AttributeSchema kUi[] = {
    {.name = "width", .kind = Kind::WholePixels, .minimum = 1, .maximum = 16384, .fallback = "640",
     .doc = "the width the UI is designed for; glint snap --size overrides it"},
    {.name = "height", .kind = Kind::WholePixels, .minimum = 1, .maximum = 16384, .fallback = "360",
     .doc = "the height the UI is designed for; glint snap --size overrides it"},
    {.name = "scale", .kind = Kind::Enum, .names = kScalePolicies, .fallback = "device",
     .doc = "how the UI fills a window of another size: device (reflow, UI units the device's pixel ratio large), "
            "fit (the declared size scaled to fit, keeping its aspect, centred) or none (reflow in pixels)"},
    {.name = "background", .kind = Kind::Color, .fallback = "#000", .doc = "what shows behind every widget"},
    {.name = "viewer-distance", .kind = Kind::Pixels, .minimum = 1, .maximum = 1e6f,
     .doc = "how far the eye is from the screen in pixels (2.5 x the larger side without it)"},
    {.name = "output", .kind = Kind::Enum, .names = kOutputs, .fallback = "rgb888",
     .doc = "the levels the post pass quantises to"},
    {.name = "dither", .kind = Kind::Boolean, .fallback = "true", .doc = "triangular dither before quantising"},
    {.name = "bloom", .kind = Kind::Number, .minimum = 0, .maximum = 1, .fallback = "0.05",
     .doc = "strength of the glow around radiance above 1; 0 turns it off"},
    {.name = "legibility-guard", .kind = Kind::Boolean, .fallback = "true",
     .doc = "backs labels whose contrast with what is behind them is under 4.5:1"},
    {.name = "reduce-transparency", .kind = Kind::Boolean, .fallback = "false",
     .doc = "draws every glass as an opaque lit plate, as an accessibility setting asks"},
    {.name = "frame-budget", .kind = Kind::Duration, .minimum = 0, .maximum = 1, .fallback = "0s",
     .doc = "frames measured longer step glass down: no dispersion, a coarser blur, opaque plates; 0s: never"},
};

const AttributeSchema kLighting[] = {
    {.name = "source", .kind = Kind::Source, .fallback = "default",
     .doc = "the built-in studio, an equirect image or a camera source"},
    {.name = "exposure", .kind = Kind::Number, .minimum = -16, .maximum = 16, .fallback = "0",
     .doc = "EV: scales radiance by 2^EV before tone mapping"},
    {.name = "tone-mapping", .kind = Kind::Enum, .names = kToneMaps, .fallback = "highlight", .doc = "HDR to display"},
    {.name = "diffuse", .kind = Kind::Enum, .names = kDiffuseMethods, .fallback = "convolution",
     .doc = "how the diffuse map is made"},
    {.name = "reflection-size", .kind = Kind::Number, .minimum = low(LightingDeclaration::kReflectionWidths),
     .maximum = high(LightingDeclaration::kReflectionWidths), .fallback = "256",
     .doc = "texels across the mirror reflection map (height is half)"},
    {.name = "specular-levels", .kind = Kind::Number, .minimum = low(LightingDeclaration::kSpecularLevels),
     .maximum = high(LightingDeclaration::kSpecularLevels), .fallback = "5",
     .doc = "roughness levels in the specular chain"},
};

const AttributeSchema kMaterial[] = {
    {.name = "name", .kind = Kind::Name, .doc = "what material=\"...\" uses", .required = true},
    {.name = "extends", .kind = Kind::Name, .doc = "the base: a built-in or defined material"},
    {.name = "albedo", .kind = Kind::Color, .fallback = "#000", .doc = "diffuse reflectance (alpha ignored)"},
    {.name = "specular", .kind = Kind::Color, .doc = "reflectance at normal incidence (Schlick's F0)"},
    {.name = "roughness", .kind = Kind::Number, .minimum = 0, .maximum = 1, .fallback = "0.5",
     .doc = "perceptual roughness, 0 a mirror"},
    {.name = "metallic", .kind = Kind::Boolean, .fallback = "false",
     .doc = "metals take their colour from specular and have no diffuse term"},
    {.name = "att-diffuse", .kind = Kind::Number, .minimum = 0, .maximum = 4, .fallback = "1",
     .doc = "the seed's attenuation of the diffuse term"},
    {.name = "att-reflection", .kind = Kind::Number, .minimum = 0, .maximum = 4, .fallback = "1",
     .doc = "the seed's attenuation of the reflection term"},
    {.name = "bump-map", .kind = Kind::Path, .doc = "height map"},
    {.name = "normal-map", .kind = Kind::Path, .doc = "tangent-space normal map"},
    {.name = "gloss-map", .kind = Kind::Path, .doc = "roughness-scale map"},
    {.name = "bump-depth", .kind = Kind::Pixels, .minimum = 0, .maximum = 64, .fallback = "1.5",
     .doc = "pixels of relief at full height of the bump map"},
    {.name = "parallax", .kind = Kind::Boolean, .fallback = "false",
     .doc = "read the detail maps where the view ray meets the bump map's relief; needs a bump-map"},
    {.name = "tint", .kind = Kind::Color, .doc = "multiplies the result, after every other attribute"},
    {.name = "ior", .kind = Kind::Number, .minimum = 1, .maximum = 3, .fallback = "1.5",
     .doc = "index of refraction of a transmissive material"},
    {.name = "frost", .kind = Kind::Number, .minimum = 0, .maximum = 1, .fallback = "0",
     .doc = "0 clear glass, 1 fully diffusing"},
    {.name = "thickness", .kind = Kind::Pixels, .minimum = 0, .maximum = 256, .fallback = "0",
     .doc = "liquid glass: the height of a lensing slab whose rounded rim bends what is behind; 0 a flat pane"},
    {.name = "dispersion", .kind = Kind::Number, .minimum = 0, .maximum = 0.5f, .fallback = "0",
     .doc = "of a lensing glass: how much the index of refraction grows from red to blue"},
    {.name = "transmission", .kind = Kind::Number, .minimum = 0, .maximum = 1, .fallback = "0",
     .doc = "0 opaque, 1 glass that shows what is behind it"},
    {.name = "anisotropy", .kind = Kind::Number, .minimum = 0, .maximum = 1, .fallback = "0",
     .doc = "stretches the highlight along the brush direction"},
    {.name = "brush-angle", .kind = Kind::Angle, .fallback = "0deg",
     .doc = "the brush direction in the screen plane, 0 along x"},
};

const AttributeSchema kValue[] = {
    {.name = "name", .kind = Kind::DataPath, .doc = "the path bindings use", .required = true},
    {.name = "type", .kind = Kind::Enum, .names = dataTypeNames(), .required = true},
    {.name = "default", .kind = Kind::DataValue,
     .doc = "the first value; 0, false, empty text or transparent without it"},
};

const AttributeSchema kList[] = {
    {.name = "name", .kind = Kind::DataPath, .doc = "the path <repeat model> and <list-view model> use",
     .required = true},
};

const AttributeSchema kField[] = {
    {.name = "name", .kind = Kind::Name, .doc = "what {item.NAME} in a template and <item NAME=\"...\"> use",
     .required = true},
    {.name = "type", .kind = Kind::Enum, .names = fieldTypeNames(), .doc = "an image is a picture's path",
     .required = true},
};

const AttributeSchema kRepeat[] = {
    {.name = "model", .kind = Kind::Text, .doc = "the list, as {path}, each of whose rows gets a copy of the template",
     .required = true},
};

const AttributeSchema kStyle[] = {
    {.name = "selector", .kind = Kind::Selector, .doc = "element names, .class and #id, comma-separated",
     .required = true},
};

const AttributeSchema kComponent[] = {
    {.name = "name", .kind = Kind::ComponentName, .doc = "the element name its instances use", .required = true},
};

const AttributeSchema kParam[] = {
    {.name = "name", .kind = Kind::Name, .doc = "what {name} in the body is replaced by", .required = true},
    {.name = "default", .kind = Kind::Text, .doc = "the argument when an instance gives none; required without it"},
};

const AttributeSchema kInclude[] = {
    {.name = "src", .kind = Kind::Path, .doc = "the <ui-fragment> file whose children stand here", .required = true},
};

const AttributeSchema kState[] = {
    {.name = "name", .kind = Kind::Enum, .names = interactionStateNames(), .required = true},
};

const AttributeSchema kTransition[] = {
    {.name = "property", .kind = Kind::Property, .doc = "the property of the widget that glides", .required = true},
    {.name = "duration", .kind = Kind::Duration, .minimum = 0, .maximum = 60, .required = true},
    {.name = "easing", .kind = Kind::Easing, .fallback = "ease"},
    {.name = "delay", .kind = Kind::Duration, .minimum = 0, .maximum = 60, .fallback = "0s"},
};

constexpr std::string_view kDirections[] = {"normal", "alternate"};

const AttributeSchema kAnimation[] = {
    {.name = "property", .kind = Kind::Property, .doc = "the property of the widget that moves", .required = true},
    {.name = "from", .kind = Kind::Text, .doc = "the value at the start of each iteration; the property's own without it"},
    {.name = "to", .kind = Kind::Text, .doc = "the value at the end of each iteration; the property's own without it"},
    {.name = "duration", .kind = Kind::Duration, .minimum = 0.01f, .maximum = 3600, .doc = "of one iteration",
     .required = true},
    {.name = "easing", .kind = Kind::Easing, .fallback = "ease", .doc = "applied within each interval between keyframes"},
    {.name = "delay", .kind = Kind::Duration, .minimum = 0, .maximum = 3600, .fallback = "0s",
     .doc = "from the start to the first iteration"},
    {.name = "repeat", .kind = Kind::Text, .fallback = "1",
     .doc = "the iterations: a whole number from 1 to 1000000, or infinite"},
    {.name = "direction", .kind = Kind::Enum, .names = kDirections, .fallback = "normal",
     .doc = "alternate runs every other iteration backwards"},
    {.name = "running", .kind = Kind::Text, .fallback = "true",
     .doc = "true, false, or a boolean binding such as {player.playing}: it starts from the beginning each time it turns true"},
};

const AttributeSchema kKeyframe[] = {
    {.name = "at", .kind = Kind::Number, .minimum = 0, .maximum = 1, .doc = "the fraction of an iteration",
     .required = true},
    {.name = "value", .kind = Kind::Text, .doc = "the property's value there", .required = true},
};

const AttributeSchema kImport[] = {
    {.name = "plugin", .kind = Kind::Text,
     .doc = "a plugin's name (NAME.so or libNAME.so beside the file, in GLINT_PLUGIN_PATH or the install's "
            "lib/glint/plugins) or a path to its library relative to the file",
     .required = true},
};

constexpr std::string_view kMaterialsHold[] = {"material", "include"};
constexpr std::string_view kDataHolds[] = {"value", "list", "include"};
constexpr std::string_view kListHolds[] = {"field", "item"};
constexpr std::string_view kBehaviour[] = {"state", "transition"};
constexpr std::string_view kWidgetBehaviour[] = {"state", "transition", "animation"};
constexpr std::string_view kAnimationHolds[] = {"keyframe"};
constexpr std::string_view kStateHolds[] = {"animation"};

const ElementSchema kElements[] = {
    {.name = "ui", .attributes = kUi, .open = true},
    {.name = "ui-fragment", .attributes = {}, .open = true},
    {.name = "import", .attributes = kImport},
    {.name = "lighting", .attributes = kLighting},
    {.name = "materials", .attributes = {}, .children = kMaterialsHold},
    {.name = "material", .attributes = kMaterial},
    {.name = "data", .attributes = {}, .children = kDataHolds},
    {.name = "value", .attributes = kValue},
    {.name = "list", .attributes = kList, .children = kListHolds},
    {.name = "field", .attributes = kField},
    {.name = "item", .attributes = {}, .takesFieldValues = true},
    {.name = "repeat", .attributes = kRepeat, .open = true},
    {.name = "style", .attributes = kStyle, .children = kBehaviour, .takesWidgetProperties = true},
    {.name = "component", .attributes = kComponent, .open = true},
    {.name = "param", .attributes = kParam},
    {.name = "slot", .attributes = {}},
    {.name = "include", .attributes = kInclude},
    {.name = "state", .attributes = kState, .children = kStateHolds, .takesWidgetProperties = true},
    {.name = "transition", .attributes = kTransition},
    {.name = "animation", .attributes = kAnimation, .children = kAnimationHolds},
    {.name = "keyframe", .attributes = kKeyframe},
};

const std::vector<std::vector<std::string_view>> kAttributeNames = [] {
    std::vector<std::vector<std::string_view>> names;
    for (const ElementSchema& element : kElements) {
        std::vector<std::string_view>& own = names.emplace_back();
        for (const AttributeSchema& attribute : element.attributes) own.push_back(attribute.name);
    }
    return names;
}();

const std::vector<std::string_view> kElementNames = [] {
    std::vector<std::string_view> names;
    for (const ElementSchema& element : kElements) names.push_back(element.name);
    for (std::string_view widget : widgetElementNames()) names.push_back(widget);
    return names;
}();

}  // namespace

std::span<const ElementSchema> elementSchemas() { return kElements; }

const ElementSchema* findElement(std::string_view name) {
    for (const ElementSchema& element : kElements) {
        if (element.name == name) return &element;
    }
    return nullptr;
}

const AttributeSchema* findAttribute(const ElementSchema& element, std::string_view name) {
    for (const AttributeSchema& attribute : element.attributes) {
        if (attribute.name == name) return &attribute;
    }
    return nullptr;
}

std::span<const std::string_view> attributeNames(const ElementSchema& element) {
    return kAttributeNames[static_cast<std::size_t>(&element - std::begin(kElements))];
}

std::span<const std::string_view> elementNames() { return kElementNames; }

bool isBuiltInElement(std::string_view name) { return std::ranges::find(kElementNames, name) != kElementNames.end(); }

std::span<const std::string_view> behaviourElements() { return kWidgetBehaviour; }

}  // namespace glint::markup
