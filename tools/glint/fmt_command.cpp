// glint fmt [--write | --check] UI.xml...: prints each file as canonical markup (runtime/interface/markup/include/markup/markup_formatter.h).
// --write rewrites the files in place; --check prints nothing and exits 1 when a file is not canonical.
// Exit 1 on a syntax error, 2 for a usage mistake.
#include "markup/include_expander.h"
#include "markup/markup_formatter.h"

#include "command_line.h"
#include "commands.h"
#include "plugin_options.h"

#include <cstdio>
#include <fstream>

namespace glint::cli {
namespace {

const std::string kFmtUsage =
    "usage: glint fmt [--write | --check] UI.xml...\n"
    "  print each UI file in canonical form\n"
    "  --write                    rewrite the files in place instead\n"
    "  --check                    print nothing; fail when a file is not canonical\n" +
    std::string(kPluginUsage);

const CommandSyntax kFmt{
    .name = "fmt",
    .usage = kFmtUsage,
    .valued = withPluginOptions({}, kPluginValued),
    .flags = withPluginOptions({"--write", "--check"}, kPluginFlags),
    .positionals = {"UI.xml"},
    .repeats = true,
};

}  // namespace

int fmtCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kFmt, arguments);
    if (!line.arguments) return line.exitStatus;
    const bool write = line.arguments->option("--write").has_value();
    const bool check = line.arguments->option("--check").has_value();
    if (write && check) return usageMistake(kFmt, "--write and --check are alternatives; give one");
    // Formatting needs no widget type, but a plugin that does not load is named as in the other commands.
    if (Result<PluginImports> plugins = readPluginOptions("fmt", *line.arguments); !plugins) {
        std::fprintf(stderr, "glint fmt: %s\n", plugins.error().c_str());
        return 1;
    }
    int failures = 0;
    for (const std::string& path : line.arguments->positionals) {
        std::optional<std::string> text = markup::readFileFromDisk(path);
        if (!text) {
            std::fprintf(stderr, "%s: error: cannot open UI file\n", path.c_str());
            ++failures;
            continue;
        }
        std::vector<Diagnostic> diagnostics;
        const std::optional<std::string> formatted = markup::formatMarkupText(path, *text, diagnostics);
        for (const Diagnostic& diagnostic : diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
        if (!formatted) {
            ++failures;
        } else if (check) {
            if (*formatted != *text) {
                std::fprintf(stderr, "%s: not formatted; run glint fmt --write %s\n", path.c_str(), path.c_str());
                ++failures;
            }
        } else if (write) {
            if (*formatted != *text && !(std::ofstream(path, std::ios::binary) << *formatted)) {
                std::fprintf(stderr, "%s: error: cannot write the file\n", path.c_str());
                ++failures;
            }
        } else {
            std::fputs(formatted->c_str(), stdout);
        }
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace glint::cli
