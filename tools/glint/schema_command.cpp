// glint schema: prints the markup's XML Schema (runtime/interface/markup/include/markup/schema_xsd.h), written from the element schema and the
// widget property table; `glint schema > runtime/interface/markup/schema/glint.xsd` regenerates the checked-in file.
// With --plugin, the plugins' widget types are declared too.
#include "markup/schema_xsd.h"
#include "markup/ui_compiler.h"

#include "command_line.h"
#include "commands.h"
#include "plugin_options.h"
#include "plugins/plugin_search.h"

#include <cstdio>

namespace glint::cli {
namespace {

const CommandSyntax kSchema{
    .name = "schema",
    .usage = "usage: glint schema [--plugin PATH]...\n"
             "  print the markup's XML Schema (runtime/interface/markup/schema/glint.xsd is its output)\n"
             "  --plugin PATH  add the elements of the plugin library PATH (repeatable)\n",
    .valued = {"--plugin"},
};

}  // namespace

int schemaCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kSchema, arguments);
    if (!line.arguments) return line.exitStatus;
    Result<PluginImports> plugins = readPluginOptions("schema", *line.arguments);
    Result<WidgetRegistry> types = plugins ? loadedWidgetTypes(plugins.value()) : Result<WidgetRegistry>(plugins.failure());
    if (!types) {
        std::fprintf(stderr, "glint schema: %s\n", types.error().c_str());
        return 1;
    }
    for (const WidgetType& type : types.value().types()) {
        if (const std::optional<std::string> mistake = markup::builtInNameMistake(type)) {
            std::fprintf(stderr, "glint schema: --plugin: %s\n", mistake->c_str());
            return 1;
        }
    }
    const std::string xsd = markup::schemaXsd(types.value());
    std::fwrite(xsd.data(), 1, xsd.size(), stdout);
    return 0;
}

}  // namespace glint::cli
