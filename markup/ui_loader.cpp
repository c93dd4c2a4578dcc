// The public face of the markup compiler: Ui::loadFile, Ui::loadString and Ui::reload. The work happens in
// ui_compiler.cpp; here a compiled tree is connected to its data model and handed to a Ui.
#include <glint/Ui.h>

#include "include_expander.h"
#include "ui_compiler.h"
#include "widgets/bindings.h"
#include "widgets/ui_tree.h"

namespace glint {

UiLoadResult Ui::loadString(std::string_view markupText, const std::string& fileName,
                            const WidgetRegistry& widgetTypes) {
    UiLoadResult result;
    std::unique_ptr<UiTree> tree = markup::compileUi(fileName, std::string(markupText), markup::readFileFromDisk,
                                                     widgetTypes, result.diagnostics);
    if (!tree) return result;
    connectBindings(*tree);
    result.ui = std::make_unique<Ui>(std::move(tree));
    return result;
}

UiLoadResult Ui::loadFile(const std::string& path, const WidgetRegistry& widgetTypes) {
    std::optional<std::string> text = markup::readFileFromDisk(path);
    if (!text) {
        UiLoadResult result;
        result.diagnostics.push_back({Severity::Error, path, 0, 0, "cannot open UI file", {}, {}});
        return result;
    }
    return loadString(*text, path, widgetTypes);
}

std::vector<Diagnostic> Ui::reload() {
    const std::string path = tree_->sourcePath;
    std::vector<Diagnostic> diagnostics;
    std::optional<std::string> text = markup::readFileFromDisk(path);
    if (!text) {
        diagnostics.push_back({Severity::Error, path, 0, 0, "cannot open UI file", {}, {}});
        return diagnostics;
    }
    std::unique_ptr<UiTree> tree = markup::compileUi(path, std::move(*text), markup::readFileFromDisk,
                                                     tree_->behaviour.widgetTypes, diagnostics);
    if (!tree) return diagnostics;
    // The data and the handlers belong to the application, not to the file: the new tree takes them over, and
    // the old tree's bindings let go of the model when it is destroyed.
    tree->behaviour.model = tree_->behaviour.model;
    tree->behaviour.handlers = tree_->behaviour.handlers;
    connectBindings(*tree);
    tree_ = std::move(tree);
    return diagnostics;
}

}  // namespace glint
