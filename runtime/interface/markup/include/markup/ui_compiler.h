#pragma once
// The markup compiler's pipeline: parse the file, splice includes, read <ui> and its definitions (lighting,
// materials, data, styles, components), build the widgets. Every error in the file is reported, not only the
// first; a file with any error gives no tree.
#include "markup/include_expander.h"

#include <glint/Diagnostic.h>
#include <glint/Plugin.h>

#include "widgets/ui_tree.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint::markup {

// What a file whose root is <ui-fragment> (an included file) gives. Refuse: an error, as a UI cannot be one.
// CheckAlone (`glint lint`): its children are checked as a <ui>'s would be, every element, attribute and value,
// and what only the including file can settle (data it binds, materials and components it uses, what its styles
// match, where its <slot/> is) is left out and named in one note; a clean fragment gives a tree.
enum class Fragments { Refuse, CheckAlone };

// What <import plugin="NAMED"/> in `importingFile` gives: the plugin, or why not. The fuzzer and tests supply
// their own, so that no markup they compile loads a library.
using PluginImporter = std::function<Result<Plugin>(const std::string& named, const std::string& importingFile)>;
// Finds and loads libraries as `imports` allows (plugins/plugin_search.h); `previous`, a reloaded UI's last imports,
// are taken again unless rebuilt.
PluginImporter pluginImporter(PluginImports imports, std::vector<Plugin> previous = {});

// Why `type` may not join a UI, or nothing: a type named like any element of the markup (the schema's element
// table, the widgets') would never be reached. In the words WidgetType::Builder refuses a widget's name with:
// "widget type 'repeat': <repeat> is a built-in element".
std::optional<std::string> builtInNameMistake(const WidgetType& type);

// `fileName` names the text in diagnostics and anchors relative paths; `reader` reads included files;
// `widgetTypes` are the custom elements the markup may use besides those its imports bring; `importer` answers
// the imports (by default each is refused).
std::unique_ptr<UiTree> compileUi(const std::string& fileName, std::string text, const FileReader& reader,
                                  const WidgetRegistry& widgetTypes, std::vector<Diagnostic>& diagnostics,
                                  Fragments fragments = Fragments::Refuse,
                                  const PluginImporter& importer = pluginImporter({.allowed = false}));

}  // namespace glint::markup
