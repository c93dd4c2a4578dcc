#include <glint/Ui.h>

#include "commands.h"

#include <cstdio>

namespace glint::cli {

int lintCommand(const std::vector<std::string>& arguments) {
    if (arguments.empty()) {
        std::fputs("usage: glint lint UI.xml...\n", stderr);
        return 2;
    }
    int failures = 0;
    for (const std::string& path : arguments) {
        const UiLoadResult result = Ui::loadFile(path);
        for (const Diagnostic& diagnostic : result.diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
        if (!result.ui) ++failures;
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace glint::cli
