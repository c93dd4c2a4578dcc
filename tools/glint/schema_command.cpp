// glint schema: prints the markup's XML Schema (runtime/interface/markup/include/markup/schema_xsd.h), written from the element schema and the
// widget property table; `glint schema > runtime/interface/markup/schema/glint.xsd` regenerates the checked-in file.
#include "markup/schema_xsd.h"

#include "commands.h"

#include <cstdio>

namespace glint::cli {

int schemaCommand(const std::vector<std::string>& arguments) {
    if (!arguments.empty()) {
        std::fputs("usage: glint schema (takes no arguments; prints the XSD)\n", stderr);
        return 2;
    }
    const std::string xsd = markup::schemaXsd();
    std::fwrite(xsd.data(), 1, xsd.size(), stdout);
    return 0;
}

}  // namespace glint::cli
