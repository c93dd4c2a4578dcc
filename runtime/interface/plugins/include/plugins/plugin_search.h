#pragma once
// Where <import plugin="NAME"/> finds its library, and whether it may load it (PluginImports).
#include <glint/Plugin.h>

#include <string>
#include <vector>

namespace glint {

// The folders a name is looked for in, in order: the importing file's, each of GLINT_PLUGIN_PATH (':'-separated),
// then the install's lib/glint/plugins (found beside the library or program, as the assets are, else the configured
// prefix's).
std::vector<std::string> pluginSearchFolders(const std::string& importingFile);

// The plugin an import names: one of `imports.loaded` by that name, else NAME.so or libNAME.so in the first search
// folder that holds one (a value with a '/' or ending in .so is a path relative to the importing file), loaded
// when `imports` allows it. Each failure names the import's plugin: not found (with the folders looked in), refused
// by `imports`, or what Plugin::load said.
// `previous` are what the UI imported when it last loaded (Ui::reload): a library among them is taken again as
// loaded unless it was rebuilt since, when a fresh copy loads (Plugin::reloaded).
Result<Plugin> importPlugin(const std::string& named, const std::string& importingFile, const PluginImports& imports,
                            const std::vector<Plugin>& previous = {});

// The widget types of the plugins a program loaded itself (imports.loaded), which every UI it loads may use as if
// the program had registered them, imported or not; fails naming an element two of them register.
Result<WidgetRegistry> loadedWidgetTypes(const PluginImports& imports);

}  // namespace glint
