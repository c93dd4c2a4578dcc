#include "command_line.h"
#include "commands.h"
#include "io/png_image.h"
#include "scene/orientation_source.h"
#include "snapshot/snapshot.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace glint::cli {

int snapCommand(const std::vector<std::string>& arguments) {
    Result<ParsedArguments> parsed =
        parseArguments(arguments, {"-o", "--output", "--size", "--scale", "--env", "--orientation", "--action",
                                   "--orientation-source", "--time"},
                       {"--inspector"});
    if (!parsed) {
        std::fprintf(stderr, "glint snap: %s\n", parsed.error().c_str());
        return 2;
    }
    const ParsedArguments& args = parsed.value();
    const std::optional<std::string> output = args.option("-o") ? args.option("-o") : args.option("--output");
    if (args.positionals.size() != 1 || !output) {
        std::fputs("usage: glint snap UI.xml -o OUT.png [--size WxH] [--scale RATIO] [--env SOURCE] [--orientation Y,P,R]\n"
                   "       [--action A] [--orientation-source SPEC [--time SECONDS]] [--inspector]\n",
                   stderr);
        return 2;
    }

    Result<SnapshotRequest> read = sceneRequest(args);
    if (!read) {
        std::fprintf(stderr, "glint snap: %s\n", read.error().c_str());
        return 2;
    }
    SnapshotRequest request = std::move(read).value();
    request.inspector = args.option("--inspector").has_value();
    if (const auto orientation = args.option("--orientation")) {
        Result<YawPitchRollDegrees> angles = parseOrientation(*orientation);
        if (!angles) {
            std::fprintf(stderr, "glint snap: %s\n", angles.error().c_str());
            return 2;
        }
        request.orientation = angles.value();
    }
    if (const auto spec = args.option("--orientation-source")) {
        if (args.option("--orientation")) {
            std::fputs("glint snap: --orientation and --orientation-source are alternatives; give one\n", stderr);
            return 2;
        }
        double seconds = 0.0;
        if (const auto time = args.option("--time")) {
            char* end = nullptr;
            seconds = std::strtod(time->c_str(), &end);
            if (time->empty() || *end != '\0' || !std::isfinite(seconds)) {
                std::fprintf(stderr, "glint snap: --time '%s' is not a number of seconds\n", time->c_str());
                return 2;
            }
        }
        Result<std::unique_ptr<OrientationSource>> source = openOrientationSource(*spec);
        Result<Orientation> sampled =
            source ? source.value()->sample(seconds) : Result<Orientation>(source.failure());
        if (!sampled) {
            std::fprintf(stderr, "glint snap: --orientation-source: %s\n", sampled.error().c_str());
            return 1;
        }
        request.orientation = yawPitchRollFromOrientation(sampled.value());
    } else if (args.option("--time")) {
        std::fputs("glint snap: --time needs --orientation-source\n", stderr);
        return 2;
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
    return 0;
}

}  // namespace glint::cli
