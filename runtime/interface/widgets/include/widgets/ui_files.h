#pragma once
// The files a UI reads besides its markup: the pictures and models its widgets show, the detail maps of its
// materials and the lighting's image. A live editor watches them with the markup (Ui::sourceFiles).
#include "widgets/ui_tree.h"

#include <filesystem>
#include <string>
#include <vector>

namespace glint {

// Appends `path` to `files` unless it is empty or there already.
void addFileOnce(std::vector<std::string>& files, const std::string& path);

// Where a picture or model named `source` is read from: a relative path is beside the UI file.
std::filesystem::path widgetFilePath(const std::filesystem::path& uiDirectory, const std::string& source);

// The files `tree` names, each once, in the order the tree names them: every widget's picture or model, every
// <material>'s bump, normal and gloss maps, and the lighting source when it is an image file.
std::vector<std::string> filesNamedBy(const UiTree& tree);

}  // namespace glint
