// glint schema: prints the markup's XML Schema (runtime/interface/markup/include/markup/schema_xsd.h), written from the element schema and the
// widget property table; `glint schema > runtime/interface/markup/schema/glint.xsd` regenerates the checked-in file.
#include "markup/schema_xsd.h"

#include "command_line.h"
#include "commands.h"

#include <cstdio>

namespace glint::cli {
namespace {

const CommandSyntax kSchema{
    .name = "schema",
    .usage = "usage: glint schema\n"
             "  print the markup's XML Schema (runtime/interface/markup/schema/glint.xsd is its output)\n",
    .valued = {},
};

}  // namespace

int schemaCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kSchema, arguments);
    if (!line.arguments) return line.exitStatus;
    const std::string xsd = markup::schemaXsd();
    std::fwrite(xsd.data(), 1, xsd.size(), stdout);
    return 0;
}

}  // namespace glint::cli
