#include "command_line.h"
#include "commands.h"
#include "io/png_image.h"
#include "plugin_options.h"
#include "scene/orientation_source.h"
#include "snapshot/snapshot.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace glint::cli {
namespace {

const std::string kSnapUsage =
    "usage: glint snap UI.xml -o OUT.png [options]\n"
    "  render one frame headless and write an 8-bit sRGB PNG\n"
    "  --size WxH                 the window in UI units (default: the size <ui> declares)\n"
    "  --scale RATIO              the device pixel ratio, 0.25..8: the image is WxH times RATIO pixels\n"
    "  --env SOURCE               the environment instead of the <lighting> source\n"
    "  --orientation Y,P,R        the device's orientation, in degrees\n"
    "  --orientation-source SPEC  the orientation an orientation source gives at --time\n"
    "  --data PATH=VALUE          set declared data, typed as declared, before the actions (repeatable)\n"
    "  --action A                 what a user did before the frame, in order (repeatable): hover:ID,\n"
    "                             press:ID, focus:ID, set:ID.PROPERTY=VALUE, scroll:ID=DX,DY (wheel\n"
    "                             pixels), drag:ID=DX,DY,SECONDS (a flick), type:ID=TEXT (into a\n"
    "                             text field), key:ID=NAME (Left, Home, Backspace, Enter, Shift+Left)\n"
    "  --time SECONDS             the frame that many seconds after the data and the actions, with\n"
    "                             transitions part way (default: every transition finished)\n"
    "  --inspector                draw the lighting maps over the frame and name them\n" +
    std::string(kPluginUsage);

const CommandSyntax kSnap{
    .name = "snap",
    .usage = kSnapUsage,
    .valued = withPluginOptions({"-o", "--output", "--size", "--scale", "--env", "--orientation",
                                 "--orientation-source", "--data", "--action", "--time"}, kPluginValued),
    .flags = withPluginOptions({"--inspector"}, kPluginFlags),
    .positionals = {"UI.xml"},
};

}  // namespace

int snapCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kSnap, arguments);
    if (!line.arguments) return line.exitStatus;
    const ParsedArguments& args = *line.arguments;
    const std::optional<std::string> output = args.option("-o") ? args.option("-o") : args.option("--output");
    if (!output) return usageMistake(kSnap, "missing option -o OUT.png");

    Result<SnapshotRequest> read = sceneRequest(args);
    if (!read) return usageMistake(kSnap, read.error());
    SnapshotRequest request = std::move(read).value();
    Result<PluginImports> plugins = readPluginOptions("snap", args);
    if (!plugins) {
        std::fprintf(stderr, "glint snap: %s\n", plugins.error().c_str());
        return 1;
    }
    request.plugins = std::move(plugins).value();
    request.inspector = args.option("--inspector").has_value();
    if (const auto orientation = args.option("--orientation")) {
        Result<YawPitchRollDegrees> angles = parseOrientation(*orientation);
        if (!angles) return usageMistake(kSnap, angles.error());
        request.orientation = angles.value();
    }
    if (const auto time = args.option("--time")) {
        char* end = nullptr;
        const double seconds = std::strtod(time->c_str(), &end);
        if (time->empty() || *end != '\0' || !std::isfinite(seconds) || seconds < 0.0) {
            return usageMistake(kSnap, "--time '" + *time + "' is not a number of seconds from 0");
        }
        request.time = seconds;
    }
    if (const auto spec = args.option("--orientation-source")) {
        if (args.option("--orientation")) {
            return usageMistake(kSnap, "--orientation and --orientation-source are alternatives; give one");
        }
        Result<std::unique_ptr<OrientationSource>> source = openOrientationSource(*spec);
        Result<Orientation> sampled =
            source ? source.value()->sample(request.time.value_or(0.0)) : Result<Orientation>(source.failure());
        if (!sampled) {
            std::fprintf(stderr, "glint snap: --orientation-source: %s\n", sampled.error().c_str());
            return 1;
        }
        request.orientation = yawPitchRollFromOrientation(sampled.value());
    }

    const SnapshotResult result = renderSnapshot(request);
    for (const Diagnostic& diagnostic : result.diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
    if (!result.ok()) {
        if (!result.error.empty()) std::fprintf(stderr, "glint snap: %s\n", result.error.c_str());
        return 1;
    }
    if (Result<bool> written = writePng(result.image, *output); !written) {
        std::fprintf(stderr, "glint snap: %s\n", written.error().c_str());
        return 1;
    }
    std::printf("wrote %s (%dx%d, %s)\n", output->c_str(), result.image.width(), result.image.height(),
                result.backend.c_str());
    for (const std::string& inspected : result.inspectorLines) std::printf("inspector: %s\n", inspected.c_str());
    return 0;
}

}  // namespace glint::cli
