// glint calibrate frames:DIR -o camera.yml [--camera front|back] [--capture N]: recovers the camera response
// (Debevec & Malik) from one capture's exposure bracket and saves the profile the linearise stage loads.
#include "capture_commands.h"
#include "command_line.h"

#include "camera/response_calibration.h"
#include "capture/rig_source.h"

#include <cstdio>

namespace glint::cli {
namespace {

const CommandSyntax kCalibrate{
    .name = "calibrate",
    .usage = "usage: glint calibrate SOURCE -o camera.yml [options]\n"
             "  recover a camera response curve from an exposure bracket\n"
             "  --camera front|back  the camera whose bracket is used (default front)\n"
             "  --capture N          the capture to use, counted from 0 (default 0)\n",
    .valued = {"-o", "--output", "--camera", "--capture"},
    .positionals = {"SOURCE"},
};

}  // namespace

int calibrateCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kCalibrate, arguments);
    if (!line.arguments) return line.exitStatus;
    const ParsedArguments& args = *line.arguments;
    const std::optional<std::string> output = args.option("-o") ? args.option("-o") : args.option("--output");
    if (!output) return usageMistake(kCalibrate, "missing option -o camera.yml");
    const std::string cameraName = args.option("--camera").value_or("front");
    if (cameraName != "front" && cameraName != "back") {
        return usageMistake(kCalibrate, "--camera '" + cameraName + "' is not 'front' or 'back'");
    }
    int captureIndex = 0;
    if (const auto text = args.option("--capture")) {
        const Result<int> index = parseCount("--capture", *text, 0, 100000);
        if (!index) return usageMistake(kCalibrate, index.error());
        captureIndex = index.value();
    }
    Result<std::unique_ptr<capture::RigSource>> source = capture::openRigSource(args.positionals.front());
    if (!source) {
        std::fprintf(stderr, "glint calibrate: %s\n", source.error().c_str());
        return 1;
    }
    Result<camera::RigFrames> frames = source.value()->grab();
    for (int i = 0; i < captureIndex && frames; ++i) frames = source.value()->grab();
    if (!frames) {
        std::fprintf(stderr, "glint calibrate: %s\n", frames.error().c_str());
        return 1;
    }
    const std::vector<camera::RawFrame>& bracket = cameraName == "front" ? frames.value().front : frames.value().back;
    if (bracket.size() < 2) {
        std::fprintf(stderr, "glint calibrate: the %s camera has %zu exposure(s) in that capture; calibration needs a bracket "
                     "of at least 2 (record one with e.g. virtual:PROBE?bracket=5)\n", cameraName.c_str(), bracket.size());
        return 1;
    }
    std::vector<Rgba8Image> decoded;
    std::vector<camera::CalibrationExposure> exposures;
    for (const camera::RawFrame& frame : bracket) {
        decoded.emplace_back(frame.width, frame.height);
        if (Result<void> ok = camera::decodeFrame(frame, decoded.back().view()); !ok) {
            std::fprintf(stderr, "glint calibrate: %s\n", ok.error().c_str());
            return 1;
        }
    }
    for (std::size_t i = 0; i < bracket.size(); ++i) exposures.push_back({decoded[i].view(), bracket[i].exposureSeconds * bracket[i].analogueGain});
    Result<camera::InverseResponse> response = camera::calibrateResponse(exposures);
    if (!response) {
        std::fprintf(stderr, "glint calibrate: %s\n", response.error().c_str());
        return 1;
    }
    if (Result<bool> saved = camera::saveResponseProfile(*output, {response.value(), cameraName, "debevec-malik"}); !saved) {
        std::fprintf(stderr, "glint calibrate: %s\n", saved.error().c_str());
        return 1;
    }
    std::printf("recovered the %s camera's response from %zu exposures; inverse response at codes 64/128/192: %.4f %.4f %.4f "
                "(green; sRGB would be %.4f %.4f %.4f); wrote %s\n", cameraName.c_str(), bracket.size(),
                double(response.value().linear(1, 64)), double(response.value().linear(1, 128)), double(response.value().linear(1, 192)),
                double(camera::InverseResponse::srgb().linear(1, 64)), double(camera::InverseResponse::srgb().linear(1, 128)),
                double(camera::InverseResponse::srgb().linear(1, 192)), output->c_str());
    return 0;
}

}  // namespace glint::cli
