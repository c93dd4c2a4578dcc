// Ui::loadFile and Ui::loadString: tinyxml2 builds the document, xml_scanner supplies the positions, and every
// problem becomes a Diagnostic with file, line and column. Nothing here throws.
#include <glint/Color.h>
#include <glint/Ui.h>

#include "schema.h"
#include "source_text.h"
#include "widgets/property_values.h"
#include "xml_scanner.h"
#include "widgets/properties.h"
#include "widgets/property_values.h"
#include "widgets/ui_tree.h"
#include "widgets/widget_defaults.h"

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

namespace glint {
namespace {

using markup::ScannedTag;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

constexpr std::string_view kToneMaps[] = {"highlight", "aces", "reinhard", "clamp"};
constexpr std::string_view kDiffuseMethods[] = {"convolution", "sh9", "approx"};

class UiBuilder {
public:
    UiBuilder(const markup::SourceText& source, std::vector<Diagnostic>& diagnostics)
        : source_(source), diagnostics_(diagnostics),
          baseDirectory_(std::filesystem::path(source.fileName()).parent_path()) {}

    std::unique_ptr<UiTree> build() {
        const markup::ScanResult scan = markup::scanXml(source_.text());
        if (scan.error) {
            report(Severity::Error, scan.error->offset, scan.error->message);
            return nullptr;
        }
        tinyxml2::XMLDocument document;
        if (document.Parse(source_.text().c_str(), source_.text().size()) != tinyxml2::XML_SUCCESS) {
            // The scanner accepted what tinyxml2 rejects (an entity, say): tinyxml2 knows only the line.
            Diagnostic d = at(Severity::Error, {document.ErrorLineNum(), 1}, document.ErrorStr());
            diagnostics_.push_back(std::move(d));
            return nullptr;
        }
        indexTags(document.RootElement(), scan.startTags);

        const XMLElement* root = document.RootElement();
        if (std::string_view(root->Name()) != "ui") {
            report(Severity::Error, *root, "the root element must be <ui>, not <" + std::string(root->Name()) + ">");
            return nullptr;
        }
        auto tree = std::make_unique<UiTree>();
        tree->sourcePath = source_.fileName();
        tree->root.kind = WidgetKind::Stack;
        tree->root.width = {Length::Unit::Fill, 0.0f};
        tree->root.height = {Length::Unit::Fill, 0.0f};
        readUi(*root, *tree);
        return hasErrors(diagnostics_) ? nullptr : std::move(tree);
    }

private:
    // tinyxml2 and the scanner both see elements depth-first in document order: pair them up.
    void indexTags(const XMLElement* root, const std::vector<ScannedTag>& tags) {
        std::size_t next = 0;
        auto visit = [&](auto&& self, const XMLElement* element) -> void {
            if (next < tags.size() && tags[next].name == element->Name()) tags_[element] = &tags[next];
            ++next;
            for (const XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
                self(self, child);
            }
        };
        visit(visit, root);
    }

    Diagnostic at(Severity severity, markup::SourcePosition position, std::string message) const {
        Diagnostic d;
        d.severity = severity;
        d.file = source_.fileName();
        d.line = position.line;
        d.column = position.column;
        d.message = std::move(message);
        d.sourceLine = std::string(source_.lineText(position.line));
        return d;
    }

    void report(Severity severity, std::size_t offset, std::string message) {
        diagnostics_.push_back(at(severity, source_.positionOf(offset), std::move(message)));
    }

    void report(Severity severity, const XMLElement& element, std::string message) {
        const auto found = tags_.find(&element);
        if (found != tags_.end()) {
            report(severity, found->second->offset, std::move(message));
        } else {
            diagnostics_.push_back(at(severity, {element.GetLineNum(), 1}, std::move(message)));
        }
    }

    // Points at the attribute's value, where the fix goes.
    void reportValue(const XMLElement& element, const XMLAttribute& attribute, std::string message) {
        const auto found = tags_.find(&element);
        const markup::ScannedAttribute* scanned = found != tags_.end() ? found->second->attribute(attribute.Name())
                                                                      : nullptr;
        if (scanned) {
            report(Severity::Error, scanned->valueOffset, std::move(message));
        } else {
            report(Severity::Error, element, std::move(message));
        }
    }

    void reportAttributeName(const XMLElement& element, const XMLAttribute& attribute, std::string message) {
        const auto found = tags_.find(&element);
        const markup::ScannedAttribute* scanned = found != tags_.end() ? found->second->attribute(attribute.Name())
                                                                      : nullptr;
        if (scanned) {
            report(Severity::Error, scanned->nameOffset, std::move(message));
        } else {
            report(Severity::Error, element, std::move(message));
        }
    }

    // Unknown attributes are errors: a misspelt attribute silently ignored is a bug the author never sees.
    bool checkAttributes(const XMLElement& element, const markup::ElementSchema& schema) {
        bool ok = true;
        for (const XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
            if (std::find(schema.attributes.begin(), schema.attributes.end(), std::string_view(a->Name())) == schema.attributes.end()) {
                reportAttributeName(element, *a,
                                    "unknown attribute '" + std::string(a->Name()) + "' on <" + element.Name() + ">" +
                                        didYouMean(a->Name(), schema.attributes));
                ok = false;
            }
        }
        return ok;
    }

    template <typename T>
    std::optional<T> expect(const XMLElement& element, const XMLAttribute& a, std::optional<T> parsed,
                            std::string_view expected) {
        if (!parsed) {
            reportValue(element, a, "invalid value '" + std::string(a.Value()) + "' for '" + a.Name() +
                                        "': expected " + std::string(expected));
        }
        return parsed;
    }

    template <std::size_t N>
    std::optional<std::size_t> expectEnum(const XMLElement& element, const XMLAttribute& a,
                                          const std::string_view (&names)[N]) {
        for (std::size_t i = 0; i < N; ++i) {
            if (names[i] == a.Value()) return i;
        }
        std::string list;
        for (std::size_t i = 0; i < N; ++i) list += (i ? ", " : "") + std::string(names[i]);
        reportValue(element, a, "invalid value '" + std::string(a.Value()) + "' for '" + a.Name() + "': expected one of " +
                                    list + didYouMean(a.Value(), names));
        return std::nullopt;
    }

    std::optional<float> expectRange(const XMLElement& element, const XMLAttribute& a, float low, float high) {
        const std::optional<float> value = parseNumber(a.Value());
        std::ostringstream expected;
        expected << "a number from " << low << " to " << high;
        if (!value || *value < low || *value > high) {
            reportValue(element, a, "invalid value '" + std::string(a.Value()) + "' for '" + a.Name() + "': expected " +
                                        expected.str());
            return std::nullopt;
        }
        return value;
    }

    // Text between tags would be silently lost: labels are elements of their own.
    void checkNoText(const XMLElement& element) {
        for (const tinyxml2::XMLNode* node = element.FirstChild(); node; node = node->NextSibling()) {
            const tinyxml2::XMLText* text = node->ToText();
            if (text && std::string_view(text->Value()).find_first_not_of(" \t\r\n") != std::string_view::npos) {
                report(Severity::Error, element, "text is not allowed inside <" + std::string(element.Name()) + ">");
                return;
            }
        }
    }

    void readUi(const XMLElement& element, UiTree& tree) {
        checkAttributes(element, *markup::findElement("ui"));
        checkNoText(element);
        for (const XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
            const std::string_view name = a->Name();
            if (name == "width" || name == "height") {
                const std::optional<int> pixels = expect(element, *a, parseInteger(a->Value()),
                                                         "a whole number of pixels from 1 to 16384");
                if (pixels && (*pixels < 1 || *pixels > 16384)) {
                    reportValue(element, *a, "'" + std::string(name) + "' must be from 1 to 16384 pixels");
                } else if (pixels) {
                    (name == "width" ? tree.declaredSize.width : tree.declaredSize.height) = *pixels;
                }
            } else if (name == "output") {
                constexpr std::string_view kOutputs[] = {"rgb888", "rgb565"};
                if (auto index = expectEnum(element, *a, kOutputs)) tree.display.output = static_cast<OutputFormat>(*index);
            } else if (name == "dither") {
                if (auto value = expect(element, *a, parseBoolean(a->Value()), "true or false")) tree.display.dither = *value;
            } else if (name == "bloom") {
                if (auto strength = expectRange(element, *a, 0.0f, 1.0f)) tree.display.bloom = *strength;
            } else if (name == "legibility-guard") {
                if (auto value = expect(element, *a, parseBoolean(a->Value()), "true or false")) {
                    tree.display.legibilityGuard = *value;
                }
            } else if (name == "viewer-distance") {
                if (auto distance = expectRange(element, *a, 1.0f, 1.0e6f)) tree.viewerDistance = *distance;
            } else if (name == "background") {
                if (auto color = expect(element, *a, parseColor(a->Value()), "a colour (#rgb, #rrggbb, "
                                                                                      "#rrggbbaa or a name)")) {
                    tree.background = srgbToLinear(glm::vec3(*color)) * color->a;
                }
            }
        }
        bool sawLighting = false;
        for (const XMLElement* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
            if (std::string_view(child->Name()) == "lighting") {
                if (sawLighting) report(Severity::Error, *child, "a <ui> has at most one <lighting> element");
                sawLighting = true;
                readLighting(*child, tree.lighting);
            } else if (auto widget = readWidget(*child)) {
                tree.root.children.push_back(std::move(widget));
            }
        }
    }

    void readLighting(const XMLElement& element, LightingDeclaration& lighting) {
        checkAttributes(element, *markup::findElement("lighting"));
        checkNoText(element);
        for (const XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
            const std::string_view name = a->Name();
            if (name == "source") {
                lighting.source = resolveSource(element, *a);
            } else if (name == "exposure") {
                if (auto ev = expectRange(element, *a, -16.0f, 16.0f)) lighting.exposureEv = *ev;
            } else if (name == "tone-mapping") {
                if (auto index = expectEnum(element, *a, kToneMaps)) lighting.toneMap = static_cast<ToneMapOperator>(*index);
            } else if (name == "diffuse") {
                if (auto index = expectEnum(element, *a, kDiffuseMethods)) {
                    lighting.diffuseMethod = static_cast<DiffuseMethod>(*index);
                }
            } else if (name == "reflection-size") {
                if (auto width = expectRange(element, *a, 16.0f, 2048.0f)) {
                    lighting.reflectionWidth = static_cast<int>(*width);
                }
            } else if (name == "specular-levels") {
                if (auto levels = expectRange(element, *a, 2.0f, 8.0f)) lighting.specularLevels = static_cast<int>(*levels);
            }
        }
        if (element.FirstChildElement()) report(Severity::Error, *element.FirstChildElement(), "<lighting> has no child elements");
    }

    // An image source is resolved against the UI file's folder and must exist, so a typo is reported here,
    // at the attribute, rather than later when the lighting is built.
    std::string resolveSource(const XMLElement& element, const XMLAttribute& a) {
        const std::string value = a.Value();
        if (value == "default") return value;
        std::filesystem::path path(value);
        if (path.is_relative()) path = baseDirectory_ / path;
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error)) {
            reportValue(element, a, "environment image '" + value + "' not found (looked for '" + path.string() + "')");
        }
        return path.string();
    }

    std::unique_ptr<Widget> readWidget(const XMLElement& element) {
        const std::string_view name = element.Name();
        const std::optional<WidgetKind> kind = widgetKindFromElement(name);
        if (!kind) {
            report(Severity::Error, element,
                   markup::findElement(name) ? "<" + std::string(name) + "> is not allowed here"
                                             : "unknown element <" + std::string(name) + ">" +
                                                   didYouMean(name, markup::elementNames(), "<", ">"));
            return nullptr;
        }
        std::unique_ptr<Widget> widget = makeWidget(*kind);

        checkNoText(element);
        for (const XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) readProperty(element, *a, *widget);
        if (widget->drawsSurface) widget->material = *builtinMaterial(widget->materialName);

        for (const XMLElement* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
            if (!widget->isContainer()) {
                report(Severity::Error, *child, "<" + std::string(name) + "> cannot contain elements");
                continue;
            }
            if (auto childWidget = readWidget(*child)) widget->children.push_back(std::move(childWidget));
        }
        return widget;
    }

    // Every widget attribute is a property of the shared table (widgets/properties.h).
    void readProperty(const XMLElement& element, const XMLAttribute& a, Widget& widget) {
        const PropertyDescriptor* property = findProperty(widget.kind, a.Name());
        if (!property) {
            const std::vector<std::string_view> names = propertyNames(widget.kind);
            reportAttributeName(element, a, "unknown attribute '" + std::string(a.Name()) + "' on <" +
                                                element.Name() + ">" + didYouMean(a.Name(), names));
            return;
        }
        std::string expected;
        const std::optional<PropertyValue> value = parsePropertyValue(*property, a.Value(), expected);
        if (!value) {
            reportValue(element, a, "invalid value '" + std::string(a.Value()) + "' for '" + a.Name() + "': " + expected);
            return;
        }
        if (property->name == "id" && !ids_.insert(a.Value()).second) {
            reportValue(element, a, "duplicate id '" + std::string(a.Value()) + "'");
            return;
        }
        if (property->name == "material" && !builtinMaterial(a.Value())) {
            const std::vector<std::string_view> names = builtinMaterialNames();
            reportValue(element, a, "unknown material '" + std::string(a.Value()) + "'" + didYouMean(a.Value(), names));
            return;
        }
        property->set(widget, *value);
    }

    const markup::SourceText& source_;
    std::vector<Diagnostic>& diagnostics_;
    std::filesystem::path baseDirectory_;
    std::unordered_map<const XMLElement*, const ScannedTag*> tags_;
    std::set<std::string> ids_;
};

}  // namespace

UiLoadResult Ui::loadString(std::string_view markupText, const std::string& fileName) {
    UiLoadResult result;
    const markup::SourceText source(fileName, std::string(markupText));
    std::unique_ptr<UiTree> tree = UiBuilder(source, result.diagnostics).build();
    if (tree) result.ui = std::make_unique<Ui>(std::move(tree));
    return result;
}

UiLoadResult Ui::loadFile(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::error_code error;
    if (!file || std::filesystem::is_directory(path, error)) {
        UiLoadResult result;
        result.diagnostics.push_back({Severity::Error, path, 0, 0, "cannot open UI file", {}, {}});
        return result;
    }
    std::ostringstream text;
    text << file.rdbuf();
    return loadString(text.str(), path);
}

}  // namespace glint
