// glint fmt [--write | --check] UI.xml...: prints each file as canonical markup (runtime/interface/markup/include/markup/markup_formatter.h).
// --write rewrites the files in place; --check prints nothing and exits 1 when a file is not canonical.
// Exit 1 on a syntax error, 2 for a usage mistake.
#include "markup/include_expander.h"
#include "markup/markup_formatter.h"

#include "commands.h"

#include <cstdio>
#include <fstream>

namespace glint::cli {

int fmtCommand(const std::vector<std::string>& arguments) {
    bool write = false, check = false;
    std::vector<std::string> paths;
    for (const std::string& argument : arguments) {
        if (argument == "--write") {
            write = true;
        } else if (argument == "--check") {
            check = true;
        } else if (argument.starts_with("-")) {
            std::fprintf(stderr, "glint fmt: unknown option '%s'\n", argument.c_str());
            return 2;
        } else {
            paths.push_back(argument);
        }
    }
    if (paths.empty() || (write && check)) {
        std::fputs("usage: glint fmt [--write | --check] UI.xml...\n", stderr);
        return 2;
    }
    int failures = 0;
    for (const std::string& path : paths) {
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
