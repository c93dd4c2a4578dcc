#include "markup/schema_xsd.h"

#include "schema.h"
#include "widgets/easing.h"
#include "widgets/properties.h"
#include "widgets/property_values.h"
#include "widgets/custom_widget_type.h"
#include "widgets/widget_defaults.h"

#include <cmath>
#include <sstream>

namespace glint::markup {
namespace {

constexpr std::string_view kHeader = R"xsd(<?xml version="1.0" encoding="UTF-8"?>
<!-- Glint markup schema, for editors (docs/markup.md is the reference). Written by `glint schema` from the element
     schema (runtime/interface/markup/src/schema.cpp) and the widget property table (runtime/interface/widgets/src/properties.cpp); after changing either,
     regenerate it with `glint schema > runtime/interface/markup/schema/glint.xsd` (tests/markup/schema_test.cpp fails until then).
     The runtime checks the same rules and reports file:line:column; `glint lint` is the final word. What XSD 1.0
     cannot express is left to it: component instances (<Card/>) and an application's widget types are elements
     named outside this file, so the content of <ui>, containers and components is checked "lax" (every built-in
     element is validated, an unknown name is skipped); the attributes of <style> and <state> are widget
     properties, checked by the runtime against the property table; ranges of values written with a unit (12px,
     150ms) and of numbers written with an exponent are the runtime's to check. -->
<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema" elementFormDefault="qualified">

  <!-- A binding to declared data ({player.volume}), an expression over it ({1 - player.volume}) or, inside a
       component, a parameter ({title}): any widget attribute may be one. The expression itself is the runtime's
       to check (docs/markup.md, Expressions); a text attribute may hold {holes} inside longer text. -->
  <xs:simpleType name="binding">
    <xs:restriction base="xs:string">
      <xs:pattern value="\{.+\}"/>
    </xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="plain-length">
    <xs:restriction base="xs:string"><xs:pattern value="fill|[0-9]+(\.[0-9]+)?(px|%)?"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="length"><xs:union memberTypes="plain-length binding"/></xs:simpleType>
  <xs:simpleType name="plain-boolean">
    <xs:restriction base="xs:string"><xs:enumeration value="true"/><xs:enumeration value="false"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="boolean"><xs:union memberTypes="plain-boolean binding"/></xs:simpleType>
  <xs:simpleType name="pixels-with-unit">
    <xs:restriction base="xs:string"><xs:pattern value="[0-9]+(\.[0-9]+)?px"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="whole-pixels-with-unit">
    <xs:restriction base="xs:string"><xs:pattern value="[1-9][0-9]*px"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="plain-angle">
    <xs:restriction base="xs:string"><xs:pattern value="-?[0-9]+(\.[0-9]+)?(deg|rad)"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="angle"><xs:union memberTypes="plain-angle binding"/></xs:simpleType>
  <xs:simpleType name="duration">
    <xs:restriction base="xs:string"><xs:pattern value="[0-9]+(\.[0-9]+)?(ms|s)"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="plain-name">
    <xs:restriction base="xs:string"><xs:pattern value="[A-Za-z_][A-Za-z0-9_\-.]*"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="name"><xs:union memberTypes="plain-name binding"/></xs:simpleType>
  <xs:simpleType name="plain-names">
    <xs:restriction base="xs:string"><xs:pattern value=" *([A-Za-z_][A-Za-z0-9_\-.]* *)*"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="names"><xs:union memberTypes="plain-names binding"/></xs:simpleType>
  <xs:simpleType name="component-name">
    <xs:restriction base="xs:string"><xs:pattern value="[A-Z][A-Za-z0-9_\-]*"/></xs:restriction>
  </xs:simpleType>
  <xs:simpleType name="data-path">
    <xs:restriction base="xs:string">
      <xs:pattern value="[A-Za-z_][A-Za-z0-9_\-]*(\.[A-Za-z_][A-Za-z0-9_\-]*)*"/>
    </xs:restriction>
  </xs:simpleType>
)xsd";

std::string number(float value) {
    if (value == std::floor(value)) return std::to_string(static_cast<long long>(value));
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string enumeration(std::span<const std::string_view> names) {
    std::string out;
    for (std::string_view name : names) out += "<xs:enumeration value=\"" + std::string(name) + "\"/>";
    return out;
}

std::string restriction(std::string_view base, std::string_view facets) {
    return "<xs:simpleType><xs:restriction base=\"" + std::string(base) + "\">" + std::string(facets) +
           "</xs:restriction></xs:simpleType>";
}

std::string range(float minimum, float maximum) {
    return "<xs:minInclusive value=\"" + number(minimum) + "\"/><xs:maxInclusive value=\"" + number(maximum) + "\"/>";
}

std::string unionOf(std::string_view memberTypes, std::string_view inlineType) {
    return "<xs:simpleType><xs:union memberTypes=\"" + std::string(memberTypes) + "\">" + std::string(inlineType) +
           "</xs:union></xs:simpleType>";
}

// An attribute's type: a named one, or an anonymous simple type written inside the declaration.
struct XsdType {
    std::string named;
    std::string anonymous;
};

XsdType typeOf(const PropertyDescriptor& property) {
    switch (property.type) {
        case PropertyType::Boolean: return {"boolean", {}};
        case PropertyType::Number:
            return {{}, unionOf(measuredInPixels(property) ? "binding pixels-with-unit" : "binding",
                                restriction("xs:decimal", range(property.minimum, property.maximum)))};
        case PropertyType::Length: return {"length", {}};
        case PropertyType::Color: return {"color", {}};
        case PropertyType::Enum: return {{}, unionOf("binding", restriction("xs:string", enumeration(property.names)))};
        case PropertyType::Text: return {"xs:string", {}};
        case PropertyType::Name: return {"name", {}};
        case PropertyType::Names: return {"names", {}};
        case PropertyType::Angle: return {"angle", {}};
        case PropertyType::Duration: return {"duration", {}};
        case PropertyType::Easing: return {"easing", {}};
    }
    return {"xs:string", {}};
}

XsdType typeOf(const AttributeSchema& attribute) {
    switch (attribute.kind) {
        case AttributeKind::Boolean: return {"plain-boolean", {}};
        case AttributeKind::Number: return {{}, restriction("xs:decimal", range(attribute.minimum, attribute.maximum))};
        case AttributeKind::Pixels:
            return {{}, unionOf("pixels-with-unit", restriction("xs:decimal", range(attribute.minimum, attribute.maximum)))};
        case AttributeKind::WholePixels:
            return {{}, unionOf("whole-pixels-with-unit", restriction("xs:integer", range(attribute.minimum, attribute.maximum)))};
        case AttributeKind::Color: return {"plain-color", {}};
        case AttributeKind::Enum: return {{}, restriction("xs:string", enumeration(attribute.names))};
        case AttributeKind::Angle: return {"plain-angle", {}};
        case AttributeKind::Duration: return {"duration", {}};
        case AttributeKind::Name: return {"plain-name", {}};
        case AttributeKind::ComponentName: return {"component-name", {}};
        case AttributeKind::DataPath: return {"data-path", {}};
        case AttributeKind::Easing: return {"easing", {}};
        case AttributeKind::Text:
        case AttributeKind::Path:
        case AttributeKind::Source:
        case AttributeKind::Selector:
        case AttributeKind::Property:
        case AttributeKind::DataValue: return {"xs:string", {}};
    }
    return {"xs:string", {}};
}

class XsdWriter {
public:
    explicit XsdWriter(const WidgetRegistry& pluginTypes) : pluginTypes_(pluginTypes) {}

    std::string run() {
        out_ = kHeader;
        writeValueTypes();
        out_ += "\n  <!-- Widgets: their attributes are the property table's. -->\n";
        for (std::string_view element : widgetElementNames()) {
            const WidgetKind kind = *widgetKindFromElement(element);
            writeWidget(kind, element, makeWidget(kind)->isContainer());
        }
        if (!pluginTypes_.types().empty()) {
            out_ += "\n  <!-- The plugins' widgets: the attributes common to widgets and those each type declares. -->\n";
            for (const WidgetType& type : pluginTypes_.types()) {
                writeWidget(WidgetClass(*type.definition()), type.element(), type.definition()->container);
            }
        }
        out_ += "\n  <!-- The other elements: their attributes are the element schema's. -->\n";
        for (const ElementSchema& element : elementSchemas()) writeElement(element);
        out_ += "</xs:schema>\n";
        return std::move(out_);
    }

private:
    // The value types whose names come from the tables the runtime parses with.
    void writeValueTypes() {
        const std::vector<std::string_view> colors = colorNames();
        std::string pattern = "#[0-9a-fA-F]{3}|#[0-9a-fA-F]{6}|#[0-9a-fA-F]{8}";
        for (std::string_view name : colors) pattern += "|" + std::string(name);
        out_ += "  <xs:simpleType name=\"plain-color\">\n    <xs:restriction base=\"xs:string\">\n      <xs:pattern value=\"" +
                pattern + "\"/>\n    </xs:restriction>\n  </xs:simpleType>\n";
        out_ += "  <xs:simpleType name=\"color\"><xs:union memberTypes=\"plain-color binding\"/></xs:simpleType>\n";
        // cubic-bezier takes its four numbers in parentheses.
        std::string easing;
        for (std::string_view name : easingNames()) {
            easing += (easing.empty() ? "" : "|") + std::string(name);
            if (name == "cubic-bezier") easing += "\\( *-?[0-9.]+ *, *-?[0-9.]+ *, *-?[0-9.]+ *, *-?[0-9.]+ *\\)";
        }
        out_ += "  <xs:simpleType name=\"easing\">\n    <xs:restriction base=\"xs:string\">\n      <xs:pattern value=\"" +
                easing + "\"/>\n    </xs:restriction>\n  </xs:simpleType>\n";
        // A handler attribute names a handler or sets data (on-click="set(nav.page, 'settings')").
        out_ += "  <xs:simpleType name=\"set-action\">\n    <xs:restriction base=\"xs:string\">\n      <xs:pattern "
                "value=\"set\\(.+,.+\\)\"/>\n    </xs:restriction>\n  </xs:simpleType>\n";
        out_ += "  <xs:simpleType name=\"handler\"><xs:union memberTypes=\"plain-name set-action binding\"/></xs:simpleType>\n";
        out_ += "  <!-- What a widget that is not a container may hold. -->\n  <xs:group name=\"behaviour\">\n    <xs:choice>";
        for (std::string_view element : behaviourElements()) out_ += "<xs:element ref=\"" + std::string(element) + "\"/>";
        out_ += "</xs:choice>\n  </xs:group>\n";
    }

    void writeWidget(const WidgetClass& widgetClass, std::string_view element, bool container) {
        // An element with a text property takes its text between its tags too (<label>Hello</label>).
        const bool mixed = findProperty(widgetClass, "text") != nullptr;
        out_ += "  <xs:element name=\"" + std::string(element) + "\">\n    <xs:complexType" +
                (mixed ? " mixed=\"true\"" : "") + ">\n";
        if (container) {
            out_ += "      <xs:sequence><xs:any processContents=\"lax\" minOccurs=\"0\" maxOccurs=\"unbounded\"/></xs:sequence>\n";
        } else {
            out_ += "      <xs:group ref=\"behaviour\" minOccurs=\"0\" maxOccurs=\"unbounded\"/>\n";
        }
        for (std::string_view name : propertyNames(widgetClass)) {
            const PropertyDescriptor& property = *findProperty(widgetClass, name);
            writeAttribute(name, name.starts_with("on-") ? XsdType{"handler", {}} : typeOf(property), {}, property.doc, false);
        }
        out_ += "    </xs:complexType>\n  </xs:element>\n";
    }

    void writeElement(const ElementSchema& element) {
        out_ += "  <xs:element name=\"" + std::string(element.name) + "\">\n    <xs:complexType>\n";
        if (element.open) {
            out_ += "      <xs:sequence><xs:any processContents=\"lax\" minOccurs=\"0\" maxOccurs=\"unbounded\"/></xs:sequence>\n";
        } else if (!element.children.empty()) {
            out_ += "      <xs:choice minOccurs=\"0\" maxOccurs=\"unbounded\">";
            for (std::string_view child : element.children) out_ += "<xs:element ref=\"" + std::string(child) + "\"/>";
            out_ += "</xs:choice>\n";
        }
        for (const AttributeSchema& attribute : element.attributes) {
            writeAttribute(attribute.name, typeOf(attribute), attribute.fallback, attribute.doc, attribute.required);
        }
        if (element.takesWidgetProperties || element.takesFieldValues) {
            out_ += "      <xs:anyAttribute namespace=\"##local\" processContents=\"skip\"/>\n";
        }
        out_ += "    </xs:complexType>\n  </xs:element>\n";
    }

    // A widget property's default depends on the widget (a button's width is not a label's): only the other
    // elements' attributes state theirs.
    void writeAttribute(std::string_view name, const XsdType& type, std::string_view fallback, std::string_view doc,
                        bool required) {
        out_ += "      <xs:attribute name=\"" + std::string(name) + "\"";
        if (!type.named.empty()) out_ += " type=\"" + type.named + "\"";
        if (required) out_ += " use=\"required\"";
        if (!fallback.empty()) out_ += " default=\"" + escaped(fallback) + "\"";
        if (doc.empty() && type.anonymous.empty()) {
            out_ += "/>\n";
            return;
        }
        out_ += ">\n";
        if (!doc.empty()) {
            out_ += "        <xs:annotation><xs:documentation>" + escaped(doc) + "</xs:documentation></xs:annotation>\n";
        }
        if (!type.anonymous.empty()) out_ += "        " + type.anonymous + "\n";
        out_ += "      </xs:attribute>\n";
    }

    static std::string escaped(std::string_view text) {
        std::string out;
        for (const char c : text) {
            switch (c) {
                case '&': out += "&amp;"; break;
                case '<': out += "&lt;"; break;
                case '>': out += "&gt;"; break;
                default: out += c;
            }
        }
        return out;
    }

    const WidgetRegistry& pluginTypes_;
    std::string out_;
};

}  // namespace

std::string schemaXsd(const WidgetRegistry& pluginTypes) { return XsdWriter(pluginTypes).run(); }

}  // namespace glint::markup
