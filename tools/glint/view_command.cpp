#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>
#include <glint/WindowBackend.h>

#include "command_line.h"
#include "commands.h"
#include "plugin_options.h"
#include "plugins/plugin_search.h"
#include "scene/orientation_source.h"
#include "snapshot/snapshot.h"
#include "viewer.h"

#include <cstdio>
#include <optional>

namespace glint::cli {
namespace {

const std::string kViewUsage =
    "usage: glint view UI.xml [options]\n"
    "  open the UI in a window, rendered live, and reload it when the file changes\n"
    "  --env SOURCE               the environment instead of the <lighting> source\n"
    "  --size WxH                 the window in UI units (default: the size <ui> declares)\n"
    "  --orientation-source SPEC  the device's orientation from a source, sampled each frame\n"
    "  --frames N                 close after N frames\n"
    "  --screenshot-prefix PATH   where the screenshot key writes its PNGs\n" +
    std::string(kPluginUsage);

const CommandSyntax kView{
    .name = "view",
    .usage = kViewUsage,
    .valued = withPluginOptions({"--env", "--size", "--orientation-source", "--frames", "--screenshot-prefix"},
                                kPluginValued),
    .flags = withPluginOptions({}, kPluginFlags),
    .positionals = {"UI.xml"},
};

}  // namespace

int viewCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kView, arguments);
    if (!line.arguments) return line.exitStatus;
    const ParsedArguments& args = *line.arguments;
    // Every option is read before the UI loads and the window opens, so that a mistake in one is named first.
    std::optional<PixelSize> requestedSize;
    if (const auto sizeText = args.option("--size")) {
        Result<PixelSize> parsedSize = parseSize(*sizeText);
        if (!parsedSize) return usageMistake(kView, parsedSize.error());
        requestedSize = parsedSize.value();
    }
    ViewerOptions options;
    options.uiPath = args.positionals.front();
    if (const auto prefix = args.option("--screenshot-prefix")) options.screenshotPrefix = *prefix;
    if (const auto frames = args.option("--frames")) {
        const Result<int> count = parseCount("--frames", *frames, 1, 1000000000);
        if (!count) return usageMistake(kView, count.error());
        options.maxFrames = count.value();
    }
    Result<PluginImports> plugins = readPluginOptions("view", args);
    if (!plugins) {
        std::fprintf(stderr, "glint view: %s\n", plugins.error().c_str());
        return 1;
    }
    const Result<WidgetRegistry> given = loadedWidgetTypes(plugins.value());
    if (!given) {
        std::fprintf(stderr, "glint view: --plugin: %s\n", given.error().c_str());
        return 1;
    }
    UiLoadResult loaded = Ui::loadFile(args.positionals.front(), given.value(), plugins.value());
    for (const Diagnostic& diagnostic : loaded.diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
    if (!loaded.ui) return 1;
    Ui& ui = *loaded.ui;
    if (Result<bool> previewed = applyPluginPreviews(ui); !previewed) {
        std::fprintf(stderr, "glint view: %s\n", previewed.error().c_str());
        return 1;
    }
    const PixelSize size = requestedSize.value_or(ui.declaredSize());

    const std::optional<std::string> environment = args.option("--env");
    const auto buildLighting = [environment](const LightingDeclaration& declared) {
        return Lighting::Builder::from(declared).source(environment.value_or(declared.source)).build();
    };
    options.buildLighting = buildLighting;
    Result<std::unique_ptr<Lighting>> lighting = buildLighting(ui.lighting());
    if (!lighting) {
        std::fprintf(stderr, "glint view: %s\n", lighting.error().c_str());
        return 1;
    }
    std::unique_ptr<OrientationSource> orientationSource;
    if (const auto spec = args.option("--orientation-source")) {
        Result<std::unique_ptr<OrientationSource>> opened = openOrientationSource(*spec);
        if (!opened) {
            std::fprintf(stderr, "glint view: --orientation-source: %s\n", opened.error().c_str());
            return 1;
        }
        orientationSource = std::move(opened.value());
        std::fprintf(stderr, "glint view: orientation from %s\n", orientationSource->describe().c_str());
    }
    Result<std::unique_ptr<WindowBackend>> window = createWindowBackend(size, "Glint - " + args.positionals.front());
    if (!window) {
        std::fprintf(stderr, "glint view: %s\n", window.error().c_str());
        return 1;
    }
    bool orientationFailing = false;
    if (orientationSource) {
        // The device rotation between environment updates (seed eq. 4.3): sampled once per frame.
        options.orientationSource = [&](double seconds) -> std::optional<Orientation> {
            Result<Orientation> sampled = orientationSource->sample(seconds);
            if (!sampled && !orientationFailing) {
                std::fprintf(stderr, "glint view: %s (using the mouse and arrow-key orientation)\n",
                             sampled.error().c_str());
            }
            orientationFailing = !sampled;
            if (!sampled) return std::nullopt;
            return sampled.value();
        };
    }
    return runViewer(ui, std::move(lighting.value()), *window.value(), options);
}

}  // namespace glint::cli
