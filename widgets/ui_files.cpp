#include "ui_files.h"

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
    for (const auto& [name, material] : tree.behaviour.materials) {
        for (const std::string* map : {&material.bumpMapPath, &material.normalMapPath, &material.glossMapPath}) {
            addFileOnce(files, *map);
        }
    }
    // Camera sources (virtual:, frames:, video:, devices) are not files: they update the maps themselves.
    const std::string& source = tree.lighting.source;
    std::error_code error;
    if (source != "default" && source != "area-light" && std::filesystem::is_regular_file(source, error)) {
        addFileOnce(files, source);
    }
    return files;
}

}  // namespace glint
