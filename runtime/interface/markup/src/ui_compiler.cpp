#include "markup/ui_compiler.h"

#include "components.h"
#include "data_declarations.h"
#include "element_checks.h"
#include "markup/markup_parser.h"
#include "material_definitions.h"
#include "schema.h"
#include "style_rules.h"
#include "unchecked_uses.h"
#include "widget_builder.h"
#include "plugins/plugin_search.h"
#include "source/source_spec.h"
#include "widgets/property_values.h"

#include <glint/Color.h>

#include <deque>
#include <filesystem>
#include <map>

namespace glint::markup {
namespace {

// What each attribute of <ui> and <lighting> sets; its schema row (schema.cpp) says how the value reads.
template <typename Target>
using Setters = std::map<std::string_view, void (*)(Target&, const AttributeValue&)>;

const Setters<UiTree> kUiSetters = {
    {"width", [](UiTree& t, const AttributeValue& v) { t.declaredSize.width = std::get<int>(v); }},
    {"height", [](UiTree& t, const AttributeValue& v) { t.declaredSize.height = std::get<int>(v); }},
    {"scale",
     [](UiTree& t, const AttributeValue& v) { t.scalePolicy = static_cast<ScalePolicy>(std::get<std::size_t>(v)); }},
    {"background",
     [](UiTree& t, const AttributeValue& v) {
         const glm::vec4 color = std::get<glm::vec4>(v);
         t.background = srgbToLinear(glm::vec3(color)) * color.a;
     }},
    {"viewer-distance", [](UiTree& t, const AttributeValue& v) { t.viewerDistance = std::get<float>(v); }},
    {"output",
     [](UiTree& t, const AttributeValue& v) { t.display.output = static_cast<OutputFormat>(std::get<std::size_t>(v)); }},
    {"dither", [](UiTree& t, const AttributeValue& v) { t.display.dither = std::get<bool>(v); }},
    {"bloom", [](UiTree& t, const AttributeValue& v) { t.display.bloom = std::get<float>(v); }},
    {"legibility-guard", [](UiTree& t, const AttributeValue& v) { t.display.legibilityGuard = std::get<bool>(v); }},
    {"reduce-transparency",
     [](UiTree& t, const AttributeValue& v) { t.display.reduceTransparency = std::get<bool>(v); }},
    {"frame-budget", [](UiTree& t, const AttributeValue& v) { t.display.frameBudgetSeconds = std::get<double>(v); }},
};

const Setters<LightingDeclaration> kLightingSetters = {
    {"source", [](LightingDeclaration& l, const AttributeValue& v) { l.source = std::get<std::string>(v); }},
    {"exposure", [](LightingDeclaration& l, const AttributeValue& v) { l.exposureEv = std::get<float>(v); }},
    {"tone-mapping",
     [](LightingDeclaration& l, const AttributeValue& v) {
         l.toneMap = static_cast<ToneMapOperator>(std::get<std::size_t>(v));
     }},
    {"diffuse",
     [](LightingDeclaration& l, const AttributeValue& v) {
         l.diffuseMethod = static_cast<DiffuseMethod>(std::get<std::size_t>(v));
     }},
    {"reflection-size",
     [](LightingDeclaration& l, const AttributeValue& v) { l.reflectionWidth = static_cast<int>(std::get<float>(v)); }},
    {"specular-levels",
     [](LightingDeclaration& l, const AttributeValue& v) { l.specularLevels = static_cast<int>(std::get<float>(v)); }},
};

void visitWidgets(Widget& widget, const auto& visit) {
    visit(widget);
    for (const auto& child : widget.children) visitWidgets(*child, visit);
}

class UiCompiler {
public:
    UiCompiler(const FileReader& reader, const PluginImporter& importer, DiagnosticSink& sink)
        : sources_(reader), importer_(importer), sink_(sink) {}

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
        tree->programWidgetTypes = widgetTypes;
        for (const WidgetType& type : widgetTypes.types()) refuseBuiltInName(root.site, "", type);
        tree->root.kind = WidgetKind::Stack;
        tree->root.width = {Length::Unit::Fill, 0.0f};
        tree->root.height = {Length::Unit::Fill, 0.0f};
        if (fragmentAlone) {
            // The fragment's children read as a <ui>'s would, where a fragment may hold the most.
            sink_.checkFragmentAlone(root.site);
            checkAttributes(root, sink_);
            checkNoText(root, sink_);
            readChildren(groupDefinitions(root), *tree);
            sink_.noteWhatIsLeft();
        } else {
            checkAttributes(root, sink_);
            checkNoText(root, sink_);
            readUiAttributes(root, *tree);
            readChildren(root, *tree);
        }
        if (sink_.hasErrors()) return nullptr;
        tree->widgets = WidgetIndex(tree->root);
        tree->widgets.reserveKeys(lastKey_);  // the keys of <repeat> templates, whose rows take keys after them
        visitWidgets(tree->root, [&](Widget& widget) { settleBehaviour(*tree, widget); });
        return tree;
    }

private:
    // A fragment included in <materials> holds <material> elements, one included in <data> <value> and <list> elements:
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
            } else if (child.isElement() && (child.name == "value" || child.name == "list")) {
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
            } else if (name == "import") {
                importPlugin(child, tree, materials);
            } else {
                widgets.push_back(&child);
            }
        }
        tree.behaviour.materials.defined = readMaterials(materials, sink_);
        DataDeclarations declarations = readData(data, sink_);
        tree.behaviour.data = std::move(declarations.declared);
        tree.behaviour.lists = std::move(declarations.lists);
        StyleSheet styleSheet;
        const PropertyReader reader{tree.behaviour, sink_};
        for (const MarkupNode* style : styles) styleSheet.add(*style, reader, unchecked_);

        WidgetBuilder builder(tree, sink_, components, styleSheet, declarations.misdeclared, unchecked_);
        for (const MarkupNode* child : widgets) builder.buildChild(*child, tree.root);
        builder.checkListViewSizes(tree.root);
        lastKey_ = builder.lastKey();
        styleSheet.warnUnmatched(tree.root, sink_);
        unchecked_.report(sink_);
    }

    // <import plugin>: the plugin's widget types join the program's, its materials the UI's <materials>. One
    // imported twice (by the UI and a fragment it includes, say) is taken once.
    void importPlugin(const MarkupNode& element, UiTree& tree, std::vector<const MarkupNode*>& materials) {
        checkAttributes(element, sink_);
        checkNoText(element, sink_);
        checkNoChildren(element, sink_);
        const MarkupAttribute* named = requireAttribute(element, "plugin", sink_);
        if (!named) return;
        Result<Plugin> imported = importer_(named->value, named->valueSite.file->text.fileName());
        if (!imported) {
            sink_.error(named->valueSite, imported.error());
            unchecked_.importFailed(named->valueSite);
            return;
        }
        const Plugin& plugin = imported.value();
        for (const std::string& warning : plugin.warnings()) sink_.warning(named->valueSite, warning);
        if (std::ranges::any_of(tree.plugins, [&](const Plugin& p) { return p.name() == plugin.name(); })) return;
        for (const WidgetType& type : plugin.widgetTypes()) {
            if (refuseBuiltInName(named->valueSite, pluginNamed(plugin), type)) continue;
            if (std::optional<std::string> owner = ownerOf(tree, type)) {
                sink_.error(named->valueSite, "plugin '" + plugin.name() + "' registers <" + type.element() +
                                                  ">, which " + *owner + " registers too");
            } else if (!tree.behaviour.widgetTypes.find(type.element())) {
                tree.behaviour.widgetTypes.add(type);
            }
        }
        for (const std::string& markup : plugin.materials()) {
            const std::string source = plugin.path().empty() ? "plugin " + plugin.name() : plugin.path();
            const SourceFile& file = sources_.add(source, "<materials>" + markup + "</materials>");
            if (std::optional<MarkupDocument> document = parseMarkup(file, sink_)) {
                materials.push_back(&pluginMaterials_.emplace_back(std::move(*document)).root());
            }
        }
        tree.plugins.push_back(plugin);
    }

    // A type named like a built-in element would never be reached: an error at `site` after `who`
    // ("plugin 'meters': ").
    bool refuseBuiltInName(const Site& site, const std::string& who, const WidgetType& type) {
        const std::optional<std::string> mistake = builtInNameMistake(type);
        if (mistake) sink_.error(site, who + *mistake);
        return mistake.has_value();
    }

    static std::string pluginNamed(const Plugin& plugin) {
        return "plugin '" + plugin.name() + "'" + (plugin.path().empty() ? "" : " (" + plugin.path() + ")") + ": ";
    }

    // Who registered `type`'s element before, or none; a type the program took from this very plugin (glint
    // --plugin) is no clash.
    static std::optional<std::string> ownerOf(const UiTree& tree, const WidgetType& type) {
        const std::string& element = type.element();
        if (const WidgetType* program = tree.programWidgetTypes.find(element)) {
            if (program->definition() == type.definition()) return std::nullopt;
            return "the program";
        }
        for (const Plugin& plugin : tree.plugins) {
            for (const WidgetType& registered : plugin.widgetTypes()) {
                if (registered.element() == element) return "plugin '" + plugin.name() + "'";
            }
        }
        return std::nullopt;
    }

    void readUiAttributes(const MarkupNode& element, UiTree& tree) {
        const ElementSchema& schema = *findElement("ui");
        for (const MarkupAttribute& a : element.attributes) {
            const AttributeSchema* row = findAttribute(schema, a.name);
            if (!row) continue;  // reported by checkAttributes
            if (auto value = readAttribute(*row, a, sink_)) kUiSetters.at(row->name)(tree, *value);
        }
    }

    void readLighting(const MarkupNode& element, LightingDeclaration& lighting) {
        checkAttributes(element, sink_);
        checkNoText(element, sink_);
        checkNoChildren(element, sink_);
        const ElementSchema& schema = *findElement("lighting");
        for (const MarkupAttribute& a : element.attributes) {
            const AttributeSchema* row = findAttribute(schema, a.name);
            if (!row) continue;
            std::optional<AttributeValue> value =
                row->kind == AttributeKind::Source ? AttributeValue(resolveSource(a)) : readAttribute(*row, a, sink_);
            if (value) kLightingSetters.at(row->name)(lighting, *value);
        }
    }

    // A source string (source/source_spec.h), parsed here so that a malformed one is reported at the attribute. The
    // files a source names (an image, the probe of virtual:, the folder of frames:, the video files of video:) are
    // resolved against the file that names it and must exist, so a typo is reported here too, rather than later
    // when the lighting is built. Devices (v4l2:, libcamera) are opened then.
    std::string resolveSource(const MarkupAttribute& a) {
        Result<SourceSpec> parsed = parseSourceSpec(a.value);
        if (!parsed) {
            sink_.error(a.valueSite, parsed.error());
            return a.value;
        }
        return resolveFiles(a, std::move(parsed.value())).format();
    }

    SourceSpec resolveFiles(const MarkupAttribute& a, SourceSpec spec) {
        switch (spec.kind) {
            case SourceKind::Image: spec.targets.front() = resolvePath(a, spec.targets.front(), "environment image", false); break;
            case SourceKind::Frames: spec.targets.front() = resolvePath(a, spec.targets.front(), "frames folder", true); break;
            case SourceKind::Virtual:
            case SourceKind::Video:
                for (std::string& file : spec.targets) file = resolvePath(a, file, "file", false);
                break;
            case SourceKind::Faults: spec.inner = std::make_shared<const SourceSpec>(resolveFiles(a, *spec.inner)); break;
            case SourceKind::BuiltIn:
            case SourceKind::V4l2:
            case SourceKind::Libcamera: break;
        }
        return spec;
    }

    std::string resolvePath(const MarkupAttribute& a, const std::string& named, const std::string& what, bool folder) {
        std::filesystem::path path(named);
        if (path.is_relative()) path = std::filesystem::path(a.valueSite.file->text.fileName()).parent_path() / path;
        std::error_code error;
        if (folder ? !std::filesystem::is_directory(path, error) : !std::filesystem::is_regular_file(path, error)) {
            sink_.error(a.valueSite, what + " '" + named + "' not found" + lookedFor(path));
        }
        return path.string();
    }

    SourceSet sources_;
    const PluginImporter& importer_;
    DiagnosticSink& sink_;
    std::deque<MarkupDocument> pluginMaterials_;  // the imported plugins' <materials>, which `materials` points into
    UncheckedUses unchecked_;                      // the uses of what a failed import would have provided
    WidgetKey lastKey_ = 0;
};

}  // namespace

std::optional<std::string> builtInNameMistake(const WidgetType& type) {
    if (!isBuiltInElement(type.element())) return std::nullopt;
    return "widget type '" + type.element() + "': <" + type.element() + "> is a built-in element";
}

PluginImporter pluginImporter(PluginImports imports, std::vector<Plugin> previous) {
    return [imports = std::move(imports), previous = std::move(previous)](const std::string& named,
                                                                          const std::string& importingFile) {
        return importPlugin(named, importingFile, imports, previous);
    };
}

std::unique_ptr<UiTree> compileUi(const std::string& fileName, std::string text, const FileReader& reader,
                                  const WidgetRegistry& widgetTypes, std::vector<Diagnostic>& diagnostics,
                                  Fragments fragments, const PluginImporter& importer) {
    DiagnosticSink sink;
    std::unique_ptr<UiTree> tree =
        UiCompiler(reader, importer, sink).compile(fileName, std::move(text), widgetTypes, fragments);
    std::vector<Diagnostic> reported = sink.take();
    diagnostics.insert(diagnostics.end(), reported.begin(), reported.end());
    return tree;
}

}  // namespace glint::markup
