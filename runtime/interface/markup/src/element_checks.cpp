#include "element_checks.h"

#include "widgets/property_values.h"

#include <algorithm>
#include <sstream>

namespace glint::markup {

bool checkAttributes(const MarkupNode& element, std::span<const std::string_view> allowed, DiagnosticSink& sink) {
    bool ok = true;
    for (const MarkupAttribute& a : element.attributes) {
        if (std::find(allowed.begin(), allowed.end(), a.name) != allowed.end()) continue;
        sink.error(a.nameSite, "unknown attribute '" + a.name + "' on <" + element.name + ">" + didYouMean(a.name, allowed));
        ok = false;
    }
    return ok;
}

bool checkAttributes(const MarkupNode& element, DiagnosticSink& sink) {
    return checkAttributes(element, attributeNames(*findElement(element.name)), sink);
}

const MarkupAttribute* requireAttribute(const MarkupNode& element, std::string_view name, DiagnosticSink& sink) {
    const MarkupAttribute* attribute = element.attribute(name);
    if (!attribute) sink.error(element.site, "missing required attribute '" + std::string(name) + "' on <" + element.name + ">");
    return attribute;
}

void checkNoText(const MarkupNode& element, DiagnosticSink& sink) {
    for (const MarkupNode& child : element.children) {
        if (child.kind == MarkupNode::Kind::Text) {
            sink.error(element.site, "text is not allowed inside <" + element.name + ">");
            return;
        }
    }
}

void checkNoChildren(const MarkupNode& element, DiagnosticSink& sink) {
    for (const MarkupNode& child : element.children) {
        if (child.isElement()) {
            sink.error(child.site, "<" + element.name + "> cannot contain elements");
            return;
        }
    }
}

void reportInvalidValue(const MarkupAttribute& attribute, std::string_view expected, DiagnosticSink& sink) {
    sink.error(attribute.valueSite,
               "invalid value '" + attribute.value + "' for '" + attribute.name + "': " + std::string(expected));
}

std::string lookedFor(const std::filesystem::path& path) {
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(path, error);
    return " (looked for '" + (error ? path : absolute.lexically_normal()).string() + "')";
}

std::optional<float> readNumber(const MarkupAttribute& attribute, float low, float high, DiagnosticSink& sink) {
    const std::optional<float> value = parseNumber(attribute.value);
    if (!value || *value < low || *value > high) {
        std::ostringstream expected;
        expected << "expected a number from " << low << " to " << high;
        reportInvalidValue(attribute, expected.str(), sink);
        return std::nullopt;
    }
    return value;
}

std::optional<bool> readBoolean(const MarkupAttribute& attribute, DiagnosticSink& sink) {
    const std::optional<bool> value = parseBoolean(attribute.value);
    if (!value) reportInvalidValue(attribute, "expected true or false", sink);
    return value;
}

std::optional<glm::vec4> readColor(const MarkupAttribute& attribute, DiagnosticSink& sink) {
    const std::optional<glm::vec4> value = parseColor(attribute.value);
    if (!value) reportInvalidValue(attribute, "expected a colour (#rgb, #rrggbb, #rrggbbaa or a name)", sink);
    return value;
}

std::optional<double> readDuration(const MarkupAttribute& attribute, float low, float high, DiagnosticSink& sink) {
    const std::optional<double> value = parseDuration(attribute.value);
    if (!value || *value < low || *value > high) {
        std::ostringstream expected;
        expected << "expected a duration from " << low << " to " << high << " seconds with its unit (150ms or 0.2s)";
        reportInvalidValue(attribute, expected.str(), sink);
        return std::nullopt;
    }
    return value;
}

std::optional<Easing> readEasing(const MarkupAttribute& attribute, DiagnosticSink& sink) {
    const std::optional<Easing> easing = parseEasing(attribute.value);
    if (!easing) reportInvalidValue(attribute, easingExpected(attribute.value), sink);
    return easing;
}

std::optional<std::size_t> readEnum(const MarkupAttribute& attribute, std::span<const std::string_view> names,
                                    DiagnosticSink& sink) {
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == attribute.value) return i;
    }
    reportInvalidValue(attribute, "expected one of " + listOfNames(names) + didYouMean(attribute.value, names), sink);
    return std::nullopt;
}

std::optional<AttributeValue> readAttribute(const AttributeSchema& schema, const MarkupAttribute& attribute,
                                            DiagnosticSink& sink) {
    auto read = [](const auto& value) -> std::optional<AttributeValue> {
        if (!value) return std::nullopt;
        return *value;
    };
    switch (schema.kind) {
        case AttributeKind::Boolean: return read(readBoolean(attribute, sink));
        case AttributeKind::Number: return read(readNumber(attribute, schema.minimum, schema.maximum, sink));
        case AttributeKind::Pixels: {
            const std::optional<float> pixels = parsePixels(attribute.value);
            if (pixels && *pixels >= schema.minimum && *pixels <= schema.maximum) return *pixels;
            std::ostringstream expected;
            expected << "expected a number of pixels from " << schema.minimum << " to " << schema.maximum
                     << " (such as 12 or 12px)";
            reportInvalidValue(attribute, expected.str(), sink);
            return std::nullopt;
        }
        case AttributeKind::WholePixels: {
            const std::optional<int> pixels = parseWholePixels(attribute.value);
            if (pixels && static_cast<float>(*pixels) >= schema.minimum && static_cast<float>(*pixels) <= schema.maximum) {
                return *pixels;
            }
            std::ostringstream expected;
            expected << "expected a whole number of pixels from " << schema.minimum << " to " << schema.maximum
                     << " (such as 640 or 640px)";
            reportInvalidValue(attribute, expected.str(), sink);
            return std::nullopt;
        }
        case AttributeKind::Color: return read(readColor(attribute, sink));
        case AttributeKind::Enum: return read(readEnum(attribute, schema.names, sink));
        case AttributeKind::Angle: {
            const std::optional<float> radians = parseAngle(attribute.value);
            if (!radians) reportInvalidValue(attribute, "expected an angle with its unit (30deg or 0.5rad)", sink);
            return read(radians);
        }
        case AttributeKind::Duration: return read(readDuration(attribute, schema.minimum, schema.maximum, sink));
        case AttributeKind::Text:
        case AttributeKind::Name:
        case AttributeKind::ComponentName:
        case AttributeKind::DataPath:
        case AttributeKind::Path:
        case AttributeKind::Source:
        case AttributeKind::Selector:
        case AttributeKind::Property:
        case AttributeKind::Easing:
        case AttributeKind::DataValue: return attribute.value;
    }
    return std::nullopt;
}

std::string listOfNames(std::span<const std::string_view> names) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + std::string(names[i]);
    return list;
}

}  // namespace glint::markup
