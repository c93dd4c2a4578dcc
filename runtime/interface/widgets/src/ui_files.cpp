#include "widgets/ui_files.h"

#include "source/source_spec.h"

#include <algorithm>

namespace glint {
namespace {

void addWidgetFiles(const Widget& widget, const std::filesystem::path& uiDirectory, std::vector<std::string>& files) {
    if (widget.kind == WidgetKind::Image || widget.kind == WidgetKind::Model) {
        if (!widget.source.empty()) addFileOnce(files, widgetFilePath(uiDirectory, widget.source).string());
    }
    for (const auto& child : widget.children) addWidgetFiles(*child, uiDirectory, files);
}

}  // namespace

void addFileOnce(std::vector<std::string>& files, const std::string& path) {
    if (!path.empty() && std::find(files.begin(), files.end(), path) == files.end()) files.push_back(path);
}

std::filesystem::path widgetFilePath(const std::filesystem::path& uiDirectory, const std::string& source) {
    std::filesystem::path path(source);
    return path.is_relative() ? uiDirectory / path : path;
}

std::vector<std::string> filesNamedBy(const UiTree& tree) {
    std::vector<std::string> files;
    addWidgetFiles(tree.root, std::filesystem::path(tree.sourcePath).parent_path(), files);
    for (const auto& [name, material] : tree.behaviour.materials.defined) {
        for (const std::string* map : {&material.bumpMapPath, &material.normalMapPath, &material.glossMapPath}) {
            addFileOnce(files, *map);
        }
    }
    // Of the sources only an image is a file: the built-ins are none, and camera sources (virtual:, frames:, video:,
    // devices) update the maps themselves.
    const Result<SourceSpec> source = parseSourceSpec(tree.lighting.source);
    std::error_code error;
    if (source && source.value().kind == SourceKind::Image &&
        std::filesystem::is_regular_file(source.value().targets.front(), error)) {
        addFileOnce(files, source.value().targets.front());
    }
    return files;
}

}  // namespace glint
