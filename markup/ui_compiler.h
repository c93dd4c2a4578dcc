#pragma once
// The markup compiler's pipeline: parse the file, splice includes, read <ui> and its definitions (lighting,
// materials, data, styles, components), build the widgets. Every error in the file is reported, not only the
// first; a file with any error gives no tree.
#include "include_expander.h"

#include <glint/Diagnostic.h>

#include "widgets/ui_tree.h"

#include <memory>
#include <string>
#include <vector>

namespace glint::markup {

// `fileName` names the text in diagnostics and anchors relative paths; `reader` reads included files;
// `widgetTypes` are the custom elements the markup may use.
std::unique_ptr<UiTree> compileUi(const std::string& fileName, std::string text, const FileReader& reader,
                                  const WidgetRegistry& widgetTypes, std::vector<Diagnostic>& diagnostics);

}  // namespace glint::markup
