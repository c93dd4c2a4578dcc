#include "ui_compiler.h"

#include "components.h"
#include "data_declarations.h"
#include "element_checks.h"
#include "markup_parser.h"
#include "material_definitions.h"
#include "schema.h"
#include "style_rules.h"
#include "widget_builder.h"
#include "widgets/property_values.h"

#include <glint/Color.h>

#include <filesystem>

namespace glint::markup {
namespace {

constexpr std::string_view kToneMaps[] = {"highlight", "aces", "reinhard", "clamp"};
constexpr std::string_view kDiffuseMethods[] = {"convolution", "sh9", "approx"};

void visitWidgets(Widget& widget, const auto& visit) {
    visit(widget);
    for (const auto& child : widget.children) visitWidgets(*child, visit);
}

class UiCompiler {
public:
    UiCompiler(const FileReader& reader, DiagnosticSink& sink) : sources_(reader), sink_(sink) {}

    // `fragments` says what a <ui-fragment> root is: refused (a UI to load), or checked alone (`glint lint`).
    std::unique_ptr<UiTree> compile(const std::string& fileName, std::string text, const WidgetRegistry& widgetTypes,
                                    Fragments fragments) {
        const SourceFile& file = sources_.add(fileName, std::move(text));
        std::optional<MarkupDocument> document = parseMarkup(file, sink_);
        if (!document) return nullptr;
        MarkupNode& root = document->root();
        const bool fragmentAlone = root.name == "ui-fragment" && fragments == Fragments::CheckAlone;
        if (root.name != "ui" && !fragmentAlone) {
            sink_.error(root.site, "the root element must be <ui>, not <" + root.name + ">" +
                                       (root.name == "ui-fragment" ? " (a fragment is loaded through the <ui> that "
                                                                     "includes it; glint lint checks it alone)"
                                                                   : ""));
            return nullptr;
        }
        expandIncludes(root, file, sources_, sink_);

        auto tree = std::make_unique<UiTree>();
        tree->sourcePath = fileName;
        tree->behaviour.widgetTypes = widgetTypes;
        tree->root.kind = WidgetKind::Stack;
        tree->root.width = {Length::Unit::Fill, 0.0f};
        tree->root.height = {Length::Unit::Fill, 0.0f};
        if (fragmentAlone) {
            // The fragment's children read as a <ui>'s would, where a fragment may hold the most.
            sink_.checkFragmentAlone(root.site);
            for (const MarkupAttribute& a : root.attributes) {
                sink_.error(a.nameSite, "unknown attribute '" + a.name + "' on <ui-fragment>");
            }
            checkNoText(root, sink_);
            readChildren(groupDefinitions(root), *tree);
            sink_.noteWhatIsLeft();
        } else {
            checkAttributes(root, findElement("ui")->attributes, sink_);
            checkNoText(root, sink_);
            readUiAttributes(root, *tree);
            readChildren(root, *tree);
        }
        if (sink_.hasErrors()) return nullptr;
        visitWidgets(tree->root, [&](Widget& widget) { settleBehaviour(*tree, widget); });
        return tree;
    }

private:
    // A fragment included in <materials> holds <material> elements, one included in <data> <value> elements:
    // alone, they are read as if their group element held them.
    static MarkupNode groupDefinitions(const MarkupNode& fragment) {
        MarkupNode grouped = fragment;
        grouped.children.clear();
        MarkupNode materials;
        materials.name = "materials";
        materials.site = fragment.site;
        MarkupNode data;
        data.name = "data";
        data.site = fragment.site;
        for (const MarkupNode& child : fragment.children) {
            if (child.isElement() && child.name == "material") {
                materials.children.push_back(child);
            } else if (child.isElement() && child.name == "value") {
                data.children.push_back(child);
            } else {
                grouped.children.push_back(child);
            }
        }
        if (!materials.children.empty()) grouped.children.push_back(std::move(materials));
        if (!data.children.empty()) grouped.children.push_back(std::move(data));
        return grouped;
    }

    // The children of <ui>: definitions first (lighting, materials, data, styles, components), then the widgets.
    void readChildren(const MarkupNode& element, UiTree& tree) {
        std::vector<const MarkupNode*> materials, data, styles, widgets;
        ComponentLibrary components;
        const MarkupNode* lighting = nullptr;
        for (const MarkupNode& child : element.children) {
            if (!child.isElement()) continue;
            const std::string_view name = child.name;
            if (name == "lighting") {
                if (lighting) sink_.error(child.site, "a <ui> has at most one <lighting> element");
                lighting = &child;
                readLighting(child, tree.lighting);
            } else if (name == "materials") {
                materials.push_back(&child);
            } else if (name == "data") {
                data.push_back(&child);
            } else if (name == "style") {
                styles.push_back(&child);
            } else if (name == "component") {
                components.define(child, sink_);
            } else {
                widgets.push_back(&child);
            }
        }
        tree.behaviour.materials = readMaterials(materials, sink_);
        DataDeclarations declarations = readData(data, sink_);
        tree.behaviour.data = std::move(declarations.declared);
        StyleSheet styleSheet;
        const PropertyReader reader{tree.behaviour, sink_};
        for (const MarkupNode* style : styles) styleSheet.add(*style, reader);

        WidgetBuilder builder(tree, sink_, components, styleSheet, declarations.misdeclared);
        for (const MarkupNode* child : widgets) {
            if (std::unique_ptr<Widget> widget = builder.build(*child)) tree.root.children.push_back(std::move(widget));
        }
        styleSheet.warnUnmatched(tree.root, sink_);
    }

    void readUiAttributes(const MarkupNode& element, UiTree& tree) {
        for (const MarkupAttribute& a : element.attributes) {
            const std::string_view name = a.name;
            if (name == "width" || name == "height") {
                const std::optional<int> pixels = parseWholePixels(a.value);
                if (!pixels || *pixels < 1 || *pixels > 16384) {
                    reportInvalidValue(a, "expected a whole number of pixels from 1 to 16384 (such as 640 or 640px)", sink_);
                } else {
                    (name == "width" ? tree.declaredSize.width : tree.declaredSize.height) = *pixels;
                }
            } else if (name == "output") {
                constexpr std::string_view kOutputs[] = {"rgb888", "rgb565"};
                if (auto index = readEnum(a, kOutputs, sink_)) tree.display.output = static_cast<OutputFormat>(*index);
            } else if (name == "dither") {
                if (auto value = readBoolean(a, sink_)) tree.display.dither = *value;
            } else if (name == "bloom") {
                if (auto strength = readNumber(a, 0.0f, 1.0f, sink_)) tree.display.bloom = *strength;
            } else if (name == "legibility-guard") {
                if (auto value = readBoolean(a, sink_)) tree.display.legibilityGuard = *value;
            } else if (name == "viewer-distance") {
                if (auto distance = readNumber(a, 1.0f, 1.0e6f, sink_)) tree.viewerDistance = *distance;
            } else if (name == "background") {
                if (auto color = readColor(a, sink_)) tree.background = srgbToLinear(glm::vec3(*color)) * color->a;
            }
        }
    }

    void readLighting(const MarkupNode& element, LightingDeclaration& lighting) {
        checkAttributes(element, findElement("lighting")->attributes, sink_);
        checkNoText(element, sink_);
        checkNoChildren(element, sink_);
        for (const MarkupAttribute& a : element.attributes) {
            const std::string_view name = a.name;
            if (name == "source") {
                lighting.source = resolveSource(a);
            } else if (name == "exposure") {
                if (auto ev = readNumber(a, -16.0f, 16.0f, sink_)) lighting.exposureEv = *ev;
            } else if (name == "tone-mapping") {
                if (auto index = readEnum(a, kToneMaps, sink_)) lighting.toneMap = static_cast<ToneMapOperator>(*index);
            } else if (name == "diffuse") {
                if (auto index = readEnum(a, kDiffuseMethods, sink_)) {
                    lighting.diffuseMethod = static_cast<DiffuseMethod>(*index);
                }
            } else if (name == "reflection-size") {
                if (auto width = readNumber(a, 16.0f, 2048.0f, sink_)) lighting.reflectionWidth = static_cast<int>(*width);
            } else if (name == "specular-levels") {
                if (auto levels = readNumber(a, 2.0f, 8.0f, sink_)) lighting.specularLevels = static_cast<int>(*levels);
            }
        }
    }

    // A source string (docs/capture.md): a built-in environment, a camera source KIND:TARGET?OPTIONS, or an image
    // file. The file or folder a source names (an image, the probe of virtual:, the folder of frames:, the video
    // files of video:) is resolved against the file that names it and must exist, so a typo is reported here, at
    // the attribute, rather than later when the lighting is built. Devices (v4l2:, libcamera) are opened then.
    std::string resolveSource(const MarkupAttribute& a) {
        const std::string& value = a.value;
        if (value == "default" || value == "area-light") return value;
        const std::size_t colon = value.find(':');
        const std::string kind = colon == std::string::npos ? std::string() : value.substr(0, colon);
        if (kind == "v4l2" || kind == "libcamera" || value == "libcamera") return value;
        if (kind != "virtual" && kind != "frames" && kind != "video") {
            return resolvePath(a, value, "environment image", false);
        }
        const std::size_t query = std::min(value.find('?'), value.size());
        std::string resolved = kind + ":";
        // video:FRONT,BACK names two files; the others one.
        std::size_t at = colon + 1;
        while (at <= query) {
            const std::size_t end = kind == "video" ? std::min(value.find(',', at), query) : query;
            if (at > colon + 1) resolved += ",";
            resolved += resolvePath(a, value.substr(at, end - at), kind == "frames" ? "frames folder" : "file", kind == "frames");
            at = end + 1;
        }
        return resolved + value.substr(query);
    }

    std::string resolvePath(const MarkupAttribute& a, const std::string& named, const std::string& what, bool folder) {
        std::filesystem::path path(named);
        if (path.is_relative()) path = std::filesystem::path(a.valueSite.file->text.fileName()).parent_path() / path;
        std::error_code error;
        if (folder ? !std::filesystem::is_directory(path, error) : !std::filesystem::is_regular_file(path, error)) {
            sink_.error(a.valueSite, what + " '" + named + "' not found (looked for '" + path.string() + "')");
        }
        return path.string();
    }

    SourceSet sources_;
    DiagnosticSink& sink_;
};

}  // namespace

std::unique_ptr<UiTree> compileUi(const std::string& fileName, std::string text, const FileReader& reader,
                                  const WidgetRegistry& widgetTypes, std::vector<Diagnostic>& diagnostics,
                                  Fragments fragments) {
    DiagnosticSink sink;
    std::unique_ptr<UiTree> tree = UiCompiler(reader, sink).compile(fileName, std::move(text), widgetTypes, fragments);
    std::vector<Diagnostic> reported = sink.take();
    diagnostics.insert(diagnostics.end(), reported.begin(), reported.end());
    return tree;
}

}  // namespace glint::markup
