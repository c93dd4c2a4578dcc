// glint lint [--werror] UI.xml...: checks UI files as the runtime loads them and prints every diagnostic; an
// include fragment is checked for what it can be alone (runtime/interface/markup/include/markup/ui_compiler.h, Fragments::CheckAlone).
// Exit 0 when clean, 1 when any file has errors (or warnings, with --werror), 2 for a usage mistake.
#include <glint/Diagnostic.h>

#include "command_line.h"
#include "commands.h"
#include "markup/include_expander.h"
#include "markup/ui_compiler.h"

#include <algorithm>
#include <cstdio>
#include <optional>

namespace glint::cli {
namespace {

const CommandSyntax kLint{
    .name = "lint",
    .usage = "usage: glint lint [--werror] UI.xml...\n"
             "  check UI files as the runtime loads them and print their diagnostics\n"
             "  --werror  fail on warnings too\n",
    .valued = {},
    .flags = {"--werror"},
    .positionals = {"UI.xml"},
    .repeats = true,
};

}  // namespace

int lintCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kLint, arguments);
    if (!line.arguments) return line.exitStatus;
    const bool warningsAreErrors = line.arguments->option("--werror").has_value();
    int failures = 0;
    for (const std::string& path : line.arguments->positionals) {
        std::vector<Diagnostic> diagnostics;
        if (std::optional<std::string> text = markup::readFileFromDisk(path)) {
            markup::compileUi(path, std::move(*text), markup::readFileFromDisk, {}, diagnostics,
                              markup::Fragments::CheckAlone);
        } else {
            diagnostics.push_back({Severity::Error, path, 0, 0, "cannot open UI file", {}, {}});
        }
        for (const Diagnostic& diagnostic : diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
        const bool warned = std::any_of(diagnostics.begin(), diagnostics.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::Warning; });
        if (hasErrors(diagnostics) || (warningsAreErrors && warned)) ++failures;
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace glint::cli
