#include "animation_reader.h"

#include "binding_compiler.h"
#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"
#include "widgets/transitions.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace glint::markup {
namespace {

// The property the animation moves, or nothing after reporting why it cannot.
const PropertyDescriptor* animatedProperty(const MarkupAttribute& attribute, const WidgetClass& kind,
                                           DiagnosticSink& sink) {
    const PropertyDescriptor* property = findProperty(kind, attribute.value);
    if (!property) {
        reportInvalidValue(attribute,
                           "expected a property of <" + std::string(elementName(kind)) + ">" +
                               didYouMean(attribute.value, propertyNames(kind)),
                           sink);
        return nullptr;
    }
    if (!isAnimatable(property->type)) {
        sink.error(attribute.valueSite, "'" + attribute.value + "' cannot be animated: it has no values in between; "
                                                                 "numbers, angles, colours and lengths can");
        return nullptr;
    }
    return property;
}

std::optional<PropertyValue> readValue(const MarkupAttribute& attribute, const PropertyDescriptor& property,
                                       DiagnosticSink& sink) {
    std::string expected;
    std::optional<PropertyValue> value = parsePropertyValue(property, attribute.value, expected);
    if (!value) reportInvalidValue(attribute, expected + " (the type of '" + std::string(property.name) + "')", sink);
    return value;
}

// repeat="N" with N a whole number from 1, or "infinite" (none); false after reporting a bad one.
bool readRepeat(const MarkupAttribute& attribute, std::optional<int>& iterations, DiagnosticSink& sink) {
    if (attribute.value == "infinite") {
        iterations.reset();
        return true;
    }
    const std::optional<float> count = parseNumber(attribute.value);
    if (!count || *count < 1.0f || *count > 1e6f || std::floor(*count) != *count) {
        reportInvalidValue(attribute, "expected a whole number of iterations from 1 to 1000000, or infinite", sink);
        return false;
    }
    iterations = static_cast<int>(*count);
    return true;
}

}  // namespace

std::optional<Animation> readAnimation(const MarkupNode& element, const WidgetClass& kind, const BindingNames& names,
                                       DiagnosticSink& sink) {
    checkAttributes(element, sink);
    checkNoText(element, sink);
    // Every attribute is checked even when one is wrong, so that one error does not hide the next.
    const MarkupAttribute* propertyAttribute = requireAttribute(element, "property", sink);
    const MarkupAttribute* duration = requireAttribute(element, "duration", sink);
    const PropertyDescriptor* property = propertyAttribute ? animatedProperty(*propertyAttribute, kind, sink) : nullptr;
    bool ok = property && duration;
    Animation animation;
    animation.property = property;

    const ElementSchema& schema = *findElement("animation");
    const auto read = [&](std::string_view name) -> std::optional<AttributeValue> {
        const MarkupAttribute* attribute = element.attribute(name);
        if (!attribute) return std::nullopt;
        std::optional<AttributeValue> value = readAttribute(*findAttribute(schema, name), *attribute, sink);
        ok = ok && value;
        return value;
    };
    if (const auto seconds = read("duration")) animation.durationSeconds = std::get<double>(*seconds);
    if (const auto seconds = read("delay")) animation.delaySeconds = std::get<double>(*seconds);
    if (const auto direction = read("direction")) animation.alternate = std::get<std::size_t>(*direction) == 1;
    animation.easing = *parseEasing("ease");
    if (const MarkupAttribute* easing = element.attribute("easing")) {
        if (const std::optional<Easing> curve = readEasing(*easing, sink)) {
            animation.easing = *curve;
        } else {
            ok = false;
        }
    }
    if (const MarkupAttribute* repeat = element.attribute("repeat")) {
        ok = readRepeat(*repeat, animation.iterations, sink) && ok;
    }
    if (const MarkupAttribute* running = element.attribute("running")) {
        if (running->value.find('{') != std::string::npos) {
            // Read as any boolean property reads a binding: the value must be a boolean expression over data.
            std::optional<Expression> when =
                compileBinding(*running, *findPropertyByName("visible"), "animation", false, names, sink);
            if (when) animation.runningWhen = std::make_shared<const Expression>(std::move(*when));
            ok = ok && when;
        } else if (const std::optional<bool> on = readBoolean(*running, sink)) {
            animation.running = *on;
        } else {
            ok = false;
        }
    }

    // The values: from at 0, to at 1, and the <keyframe>s between (or at the ends, in place of from and to).
    struct Placed {
        Keyframe keyframe;
        Site site;
    };
    std::vector<Placed> placed;
    for (const auto& [end, at] : {std::pair{"from", 0.0f}, std::pair{"to", 1.0f}}) {
        const MarkupAttribute* attribute = element.attribute(end);
        if (!attribute) continue;
        std::optional<PropertyValue> value = property ? readValue(*attribute, *property, sink) : std::nullopt;
        ok = ok && value;
        placed.push_back({{at, std::move(value)}, attribute->valueSite});
    }
    const ElementSchema& keyframeSchema = *findElement("keyframe");
    for (const MarkupNode& child : element.children) {
        if (!child.isElement()) continue;
        if (child.name != "keyframe") {
            sink.error(child.site, "<animation> holds only <keyframe> elements, not <" + child.name + ">");
            ok = false;
            continue;
        }
        checkAttributes(child, sink);
        checkNoText(child, sink);
        checkNoChildren(child, sink);
        const MarkupAttribute* at = requireAttribute(child, "at", sink);
        const MarkupAttribute* value = requireAttribute(child, "value", sink);
        const std::optional<AttributeValue> fraction = at ? readAttribute(*findAttribute(keyframeSchema, "at"), *at, sink)
                                                          : std::nullopt;
        std::optional<PropertyValue> shown = value && property ? readValue(*value, *property, sink) : std::nullopt;
        if (!fraction || !shown) {
            ok = false;
            continue;
        }
        placed.push_back({{std::get<float>(*fraction), std::move(shown)}, at->valueSite});
    }
    std::stable_sort(placed.begin(), placed.end(),
                     [](const Placed& a, const Placed& b) { return a.keyframe.at < b.keyframe.at; });
    for (std::size_t i = 1; i < placed.size(); ++i) {
        if (placed[i].keyframe.at != placed[i - 1].keyframe.at) continue;
        sink.error(placed[i].site, "<animation> has two values at " + formatNumber(placed[i].keyframe.at, std::nullopt) +
                                       " (from is at 0, to at 1)");
        ok = false;
    }
    if (placed.empty()) {
        sink.error(element.site, "<animation> has no values: give it from, to or <keyframe at value> elements");
        ok = false;
    }
    if (!ok) return std::nullopt;
    // An end left out is the property's own value, as in CSS.
    if (placed.front().keyframe.at > 0.0f) animation.keyframes.push_back({0.0f, std::nullopt});
    for (Placed& p : placed) animation.keyframes.push_back(std::move(p.keyframe));
    if (animation.keyframes.back().at < 1.0f) animation.keyframes.push_back({1.0f, std::nullopt});
    return animation;
}

}  // namespace glint::markup
