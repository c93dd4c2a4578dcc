#include "plugins/plugin_search.h"

#include "install/loaded_object.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace glint {
namespace {

namespace fs = std::filesystem;

bool namesAPath(const std::string& named) { return named.find('/') != std::string::npos || named.ends_with(".so"); }

std::string folderOf(const std::string& file) {
    const fs::path folder = fs::path(file).parent_path();
    return folder.empty() ? "." : folder.string();
}

bool isFile(const fs::path& path) {
    std::error_code error;
    return fs::is_regular_file(path, error);
}

bool inside(const fs::path& file, const std::string& folder) {
    std::error_code error;
    const fs::path resolvedFolder = fs::canonical(folder, error);
    if (error) return false;
    const fs::path resolvedFile = fs::canonical(file, error);
    if (error) return false;
    const auto [end, unused] =
        std::mismatch(resolvedFolder.begin(), resolvedFolder.end(), resolvedFile.begin(), resolvedFile.end());
    return end == resolvedFolder.end();
}

std::string joined(const std::vector<std::string>& parts) {
    std::string text;
    for (const std::string& part : parts) text += (text.empty() ? "" : ", ") + part;
    return text;
}

Result<std::string> findLibrary(const std::string& named, const std::string& importingFile) {
    if (namesAPath(named)) {
        const fs::path path =
            fs::path(named).is_absolute() ? fs::path(named) : fs::path(folderOf(importingFile)) / named;
        if (isFile(path)) return path.lexically_normal().string();
        return Error{"plugin '" + named + "' not found (looked for '" + path.lexically_normal().string() + "')"};
    }
    const std::vector<std::string> folders = pluginSearchFolders(importingFile);
    for (const std::string& folder : folders) {
        for (const std::string& file : {named + ".so", "lib" + named + ".so"}) {
            const fs::path path = fs::path(folder) / file;
            if (isFile(path)) return path.lexically_normal().string();
        }
    }
    return Error{"plugin '" + named + "' not found: no " + named + ".so or lib" + named + ".so in " + joined(folders)};
}

// The install's lib/glint/plugins: at the same relative path from the library (lib/) or the program (bin/) in any
// prefix, so a moved install finds its own; else the configured prefix's.
std::string installedPluginFolder() {
    const fs::path object = loadedObject();
    for (const char* relative : {GLINT_PLUGIN_DIR_FROM_LIBDIR, GLINT_PLUGIN_DIR_FROM_BINDIR}) {
        std::error_code error;
        const fs::path folder = (object.parent_path() / relative).lexically_normal();
        if (!object.empty() && fs::is_directory(folder, error)) return folder.string();
    }
    return GLINT_INSTALLED_PLUGIN_DIR;
}

}  // namespace

std::vector<std::string> pluginSearchFolders(const std::string& importingFile) {
    std::vector<std::string> folders{folderOf(importingFile)};
    if (const char* path = std::getenv("GLINT_PLUGIN_PATH")) {
        std::string_view rest = path;
        while (!rest.empty()) {
            const std::size_t colon = rest.find(':');
            const std::string_view folder = rest.substr(0, colon);
            if (!folder.empty()) folders.emplace_back(folder);
            rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
        }
    }
    folders.push_back(installedPluginFolder());
    return folders;
}

Result<WidgetRegistry> loadedWidgetTypes(const PluginImports& imports) {
    WidgetRegistry registry;
    for (const Plugin& plugin : imports.loaded) {
        for (const WidgetType& type : plugin.widgetTypes()) {
            if (!registry.add(type)) {
                return Error{"plugin '" + plugin.name() + "' registers <" + type.element() +
                             ">, which another plugin given registers too"};
            }
        }
    }
    return registry;
}

Result<Plugin> importPlugin(const std::string& named, const std::string& importingFile, const PluginImports& imports,
                            const std::vector<Plugin>& previous) {
    const std::string name = namesAPath(named) ? fs::path(named).stem().string() : named;
    for (const Plugin& plugin : imports.loaded) {
        if (plugin.name() == name || (!plugin.name().empty() && named == plugin.path())) return plugin;
    }
    if (!imports.allowed) return Error{"plugin '" + named + "' not loaded: this program refuses plugin imports"};
    Result<std::string> library = findLibrary(named, importingFile);
    if (!library) return library.failure();
    const auto allows = [&](const std::string& folder) { return inside(library.value(), folder); };
    if (!imports.folders.empty() && std::ranges::none_of(imports.folders, allows)) {
        return Error{"plugin '" + named + "' not loaded: '" + library.value() +
                     "' is outside the folders plugins may load from (" + joined(imports.folders) + ")"};
    }
    for (const Plugin& plugin : previous) {
        if (plugin.path() == library.value()) return plugin.changedOnDisk() ? plugin.reloaded() : plugin;
    }
    return Plugin::load(library.value());
}

}  // namespace glint
