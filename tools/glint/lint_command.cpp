// glint lint [--werror] UI.xml...: checks UI files as the runtime loads them and prints every diagnostic.
// Exit 0 when clean, 1 when any file has errors (or warnings, with --werror), 2 for a usage mistake.
#include <glint/Ui.h>

#include "commands.h"

#include <algorithm>
#include <cstdio>

namespace glint::cli {

int lintCommand(const std::vector<std::string>& arguments) {
    bool warningsAreErrors = false;
    std::vector<std::string> paths;
    for (const std::string& argument : arguments) {
        if (argument == "--werror") {
            warningsAreErrors = true;
        } else if (argument.starts_with("-")) {
            std::fprintf(stderr, "glint lint: unknown option '%s'\n", argument.c_str());
            return 2;
        } else {
            paths.push_back(argument);
        }
    }
    if (paths.empty()) {
        std::fputs("usage: glint lint [--werror] UI.xml...\n", stderr);
        return 2;
    }
    int failures = 0;
    for (const std::string& path : paths) {
        const UiLoadResult result = Ui::loadFile(path);
        for (const Diagnostic& diagnostic : result.diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
        const bool warned = std::any_of(result.diagnostics.begin(), result.diagnostics.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::Warning; });
        if (!result.ui || (warningsAreErrors && warned)) ++failures;
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace glint::cli
