// glint lint [--werror] [--contrast] UI.xml...: checks UI files as the runtime loads them and prints every
// diagnostic; an include fragment is checked for what it can be alone (runtime/interface/markup/include/markup/ui_compiler.h,
// Fragments::CheckAlone). A file that compiles is laid out at its declared size, and a row or column its children
// run past is a warning at its element (widgets/overflow.h). --contrast also draws each UI that loads, headless in
// its own environment, and warns at each text the legibility guard would have to tone or back
// (runtime/drawing/snapshot/include/snapshot/contrast_check.h).
// Exit 0 when clean, 1 when any file has errors (or warnings, with --werror), 2 for a usage mistake.
#include <glint/Diagnostic.h>

#include "command_line.h"
#include "commands.h"
#include "plugin_options.h"
#include "markup/include_expander.h"
#include "markup/ui_compiler.h"
#include "plugins/plugin_search.h"
#include "snapshot/contrast_check.h"
#include "widgets/layout.h"
#include "widgets/overflow.h"

#include <algorithm>
#include <cstdio>
#include <optional>

namespace glint::cli {
namespace {

const std::string kLintUsage =
    "usage: glint lint [--werror] [--contrast] UI.xml...\n"
    "  check UI files as the runtime loads them and print their diagnostics, and warn about rows and\n"
    "  columns whose children run past their edge at the UI's declared size\n"
    "  --werror                   fail on warnings too\n"
    "  --contrast                 draw each UI headless in its environment and warn at each text under\n"
    "                             4.5:1 against what is behind it (what the legibility guard tones or\n"
    "                             backs)\n" +
    std::string(kPluginUsage);

const CommandSyntax kLint{
    .name = "lint",
    .usage = kLintUsage,
    .valued = withPluginOptions({}, kPluginValued),
    .flags = withPluginOptions({"--werror", "--contrast"}, kPluginFlags),
    .positionals = {"UI.xml"},
    .repeats = true,
};

}  // namespace

int lintCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kLint, arguments);
    if (!line.arguments) return line.exitStatus;
    const bool warningsAreErrors = line.arguments->option("--werror").has_value();
    Result<PluginImports> plugins = readPluginOptions("lint", *line.arguments);
    if (!plugins) {
        std::fprintf(stderr, "glint lint: %s\n", plugins.error().c_str());
        return 1;
    }
    const Result<WidgetRegistry> given = loadedWidgetTypes(plugins.value());
    if (!given) {
        std::fprintf(stderr, "glint lint: --plugin: %s\n", given.error().c_str());
        return 1;
    }
    const PluginImports imports = plugins.value();  // --contrast draws each UI with the same plugins
    const markup::PluginImporter importer = markup::pluginImporter(std::move(plugins).value());
    const bool contrast = line.arguments->option("--contrast").has_value();
    int failures = 0;
    for (const std::string& path : line.arguments->positionals) {
        std::vector<Diagnostic> diagnostics;
        if (std::optional<std::string> text = markup::readFileFromDisk(path)) {
            const std::unique_ptr<UiTree> tree =
                markup::compileUi(path, std::move(*text), markup::readFileFromDisk, given.value(), diagnostics,
                                  markup::Fragments::CheckAlone, importer);
            if (tree) {
                // Laid out at its declared size (a fragment's is the default, 640 x 360) as snap draws it.
                connectBindings(*tree);
                layout(tree->root, {0.0f, 0.0f, static_cast<float>(tree->declaredSize.width),
                                    static_cast<float>(tree->declaredSize.height)}, *tree->text);
                for (Diagnostic& overflow : overflowWarnings(*tree, path)) diagnostics.push_back(std::move(overflow));
            }
        } else {
            diagnostics.push_back({Severity::Error, path, 0, 0, "cannot open UI file", {}, {}});
        }
        if (contrast && !hasErrors(diagnostics)) {
            SnapshotRequest request;
            request.uiPath = path;
            request.plugins = imports;
            HeadlessScene scene = openHeadlessScene(request);
            if (!scene.ready()) {
                diagnostics.push_back(
                    {Severity::Error, path, 0, 0, "cannot draw it to check its contrast: " + scene.error, {}, {}});
            }
            for (Diagnostic& warning : checkContrast(scene)) diagnostics.push_back(std::move(warning));
        }
        for (const Diagnostic& diagnostic : diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
        const bool warned = std::any_of(diagnostics.begin(), diagnostics.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::Warning; });
        if (hasErrors(diagnostics) || (warningsAreErrors && warned)) ++failures;
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace glint::cli
