// The public face of the markup compiler: Ui::loadFile, Ui::loadString and Ui::reload. The work happens in
// ui_compiler.cpp; here a compiled tree is connected to its data model and handed to a Ui, with the files it
// was built from.
#include <glint/Ui.h>

#include "markup/include_expander.h"
#include "markup/ui_compiler.h"
#include "widgets/ui_files.h"
#include "widgets/ui_tree.h"

namespace glint {
namespace {

struct Compiled {
    std::unique_ptr<UiTree> tree;    // null when any diagnostic is an error
    std::vector<std::string> files;  // the markup file and every file the compile asked for, found or not
};

// Compiles through a reader that records each file it is asked for (the includes), so that a tree knows every
// file it was built from: those and the ones it names (runtime/interface/widgets/include/widgets/ui_files.h).
// `previous` are the plugins a reloaded UI imported (taken again unless their library was rebuilt).
Compiled compile(const std::string& fileName, std::string text, const WidgetRegistry& widgetTypes,
                 const PluginImports& plugins, std::vector<Diagnostic>& diagnostics,
                 const std::vector<Plugin>& previous = {}) {
    Compiled compiled{nullptr, {fileName}};
    const markup::FileReader recordingReader = [&files = compiled.files](const std::string& path) {
        addFileOnce(files, path);
        return markup::readFileFromDisk(path);
    };
    compiled.tree = markup::compileUi(fileName, std::move(text), recordingReader, widgetTypes, diagnostics,
                                      markup::Fragments::Refuse, markup::pluginImporter(plugins, previous));
    if (compiled.tree) {
        compiled.tree->pluginImports = plugins;
        // A rebuilt plugin library is an edit of the UI too.
        for (const Plugin& plugin : compiled.tree->plugins) {
            if (!plugin.path().empty()) addFileOnce(compiled.files, plugin.path());
        }
        compiled.tree->sourceFiles = compiled.files;
        for (const std::string& file : filesNamedBy(*compiled.tree)) addFileOnce(compiled.tree->sourceFiles, file);
    }
    return compiled;
}

}  // namespace

UiLoadResult Ui::loadString(std::string_view markupText, const std::string& fileName,
                            const WidgetRegistry& widgetTypes, const PluginImports& plugins) {
    UiLoadResult result;
    Compiled compiled = compile(fileName, std::string(markupText), widgetTypes, plugins, result.diagnostics);
    if (!compiled.tree) return result;
    connectBindings(*compiled.tree);
    result.ui = std::unique_ptr<Ui>(new Ui(std::move(compiled.tree)));
    return result;
}

UiLoadResult Ui::loadFile(const std::string& path, const WidgetRegistry& widgetTypes, const PluginImports& plugins) {
    std::optional<std::string> text = markup::readFileFromDisk(path);
    if (!text) {
        UiLoadResult result;
        result.diagnostics.push_back({Severity::Error, path, 0, 0, "cannot open UI file", {}, {}});
        return result;
    }
    return loadString(*text, path, widgetTypes, plugins);
}

std::vector<Diagnostic> Ui::reload() {
    const std::string path = tree_->sourcePath;
    std::vector<Diagnostic> diagnostics;
    std::optional<std::string> text = markup::readFileFromDisk(path);
    if (!text) {
        diagnostics.push_back({Severity::Error, path, 0, 0, "cannot open UI file", {}, {}});
        return diagnostics;
    }
    Compiled compiled =
        compile(path, std::move(*text), tree_->programWidgetTypes, tree_->pluginImports, diagnostics, tree_->plugins);
    if (!compiled.tree) {
        // The running tree stays; what this attempt looked for is watched too, so that creating a missing
        // include, or mending one, reloads.
        for (const std::string& file : compiled.files) addFileOnce(tree_->sourceFiles, file);
        return diagnostics;
    }
    std::unique_ptr<UiTree>& tree = compiled.tree;
    // The data and the handlers belong to the application, not to the file: the new tree takes them over, and
    // the old tree's bindings let go of the model when it is destroyed.
    tree->behaviour.model = tree_->behaviour.model;
    tree->behaviour.handlers = tree_->behaviour.handlers;
    tree->clipboard = tree_->clipboard;
    connectBindings(*tree);
    const std::optional<UiTree::LaidOut> laidOut = tree_->laidOut;
    tree_ = std::move(tree);
    // Input finds the new widgets where the next frame will draw them.
    if (laidOut) layout(laidOut->framebuffer, laidOut->devicePixelRatio);
    return diagnostics;
}

}  // namespace glint
