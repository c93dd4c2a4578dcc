// glint bench: how long a UI's frames take on the headless backend, for measuring one's own UI the way
// bench/render_bench measures the samples.
#include "command_line.h"
#include "commands.h"
#include "plugin_options.h"
#include "snapshot/snapshot.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <vector>

namespace glint::cli {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The value below which `fraction` of the sorted times lie (nearest rank).
double percentile(const std::vector<double>& sorted, double fraction) {
    const std::size_t rank = static_cast<std::size_t>(fraction * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(rank, sorted.size() - 1)];
}

const std::string kBenchUsage =
    "usage: glint bench UI.xml [options]\n"
    "  render frames headless and print their times\n"
    "  --size WxH                 the window in UI units (default: the size <ui> declares)\n"
    "  --scale RATIO              the device pixel ratio, 0.25..8\n"
    "  --env SOURCE               the environment instead of the <lighting> source\n"
    "  --frames N                 how many frames to time, 1..100000 (default 60)\n"
    "  --data PATH=VALUE          set declared data, typed as declared, before the actions (repeatable)\n"
    "  --action A                 what a user did before the frames, as glint snap takes it (repeatable)\n" +
    std::string(kPluginUsage);

const CommandSyntax kBench{
    .name = "bench",
    .usage = kBenchUsage,
    .valued = withPluginOptions({"--size", "--scale", "--env", "--frames", "--data", "--action"}, kPluginValued),
    .flags = withPluginOptions({}, kPluginFlags),
    .positionals = {"UI.xml"},
};

}  // namespace

int benchCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kBench, arguments);
    if (!line.arguments) return line.exitStatus;
    const ParsedArguments& args = *line.arguments;
    Result<SnapshotRequest> read = sceneRequest(args);
    if (!read) return usageMistake(kBench, read.error());
    SnapshotRequest& request = read.value();
    Result<PluginImports> plugins = readPluginOptions("bench", args);
    if (!plugins) {
        std::fprintf(stderr, "glint bench: %s\n", plugins.error().c_str());
        return 1;
    }
    request.plugins = std::move(plugins).value();
    int frames = 60;
    if (const auto count = args.option("--frames")) {
        const Result<int> counted = parseCount("--frames", *count, 1, 100000);
        if (!counted) return usageMistake(kBench, counted.error());
        frames = counted.value();
    }

    const auto opening = std::chrono::steady_clock::now();
    HeadlessScene scene = openHeadlessScene(request);
    for (const Diagnostic& diagnostic : scene.diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
    if (!scene.ready()) {
        if (!scene.error.empty()) std::fprintf(stderr, "glint bench: %s\n", scene.error.c_str());
        return 1;
    }
    const double openMs = millisecondsSince(opening);
    // Each frame ends with the backend's present (glFinish headless): a frame is done when its pixels are.
    const auto drawFrame = [&scene]() -> Result<bool> {
        Result<bool> drawn = scene.renderer->render(*scene.ui, *scene.lighting);
        scene.backend->present();
        return drawn;
    };
    const auto first = std::chrono::steady_clock::now();
    if (Result<bool> drawn = drawFrame(); !drawn) {
        std::fprintf(stderr, "glint bench: %s\n", drawn.error().c_str());
        return 1;
    }
    const double firstMs = millisecondsSince(first);
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(frames));
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        if (Result<bool> drawn = drawFrame(); !drawn) {
            std::fprintf(stderr, "glint bench: frame %d: %s\n", i + 1, drawn.error().c_str());
            return 1;
        }
        times.push_back(millisecondsSince(start));
    }
    std::sort(times.begin(), times.end());
    const double total = std::accumulate(times.begin(), times.end(), 0.0);
    const PixelSize size = scene.backend->framebufferSize();
    std::printf("%s at %dx%d on %s\n", request.uiPath.c_str(), size.width, size.height,
                scene.backend->description().c_str());
    std::printf("  load, light and compile %.1f ms; first frame %.1f ms\n", openMs, firstMs);
    std::printf("  %d frames: median %.2f ms, least %.2f, 90th percentile %.2f, most %.2f; %.1f frames/s\n", frames,
                percentile(times, 0.5), times.front(), percentile(times, 0.9), times.back(),
                1000.0 * frames / total);
    return 0;
}

}  // namespace glint::cli
