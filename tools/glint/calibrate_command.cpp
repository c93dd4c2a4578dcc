// glint calibrate frames:DIR -o camera.yml [--camera front|back] [--capture N]: recovers the camera response
// (Debevec & Malik) from one capture's exposure bracket and saves the profile the linearise stage loads.
#include "capture_commands.h"
#include "command_line.h"

#include "camera/response_calibration.h"
#include "capture/rig_source.h"

#include <cstdio>
#include <cstdlib>

namespace glint::cli {

int calibrateCommand(const std::vector<std::string>& arguments) {
    Result<ParsedArguments> parsed = parseArguments(arguments, {"-o", "--output", "--camera", "--capture"});
    if (!parsed) {
        std::fprintf(stderr, "glint calibrate: %s\n", parsed.error().c_str());
        return 2;
    }
    const ParsedArguments& args = parsed.value();
    const std::optional<std::string> output = args.option("-o") ? args.option("-o") : args.option("--output");
    const std::string cameraName = args.option("--camera").value_or("front");
    if (args.positionals.size() != 1 || !output || (cameraName != "front" && cameraName != "back")) {
        std::fputs("usage: glint calibrate SOURCE -o camera.yml [--camera front|back] [--capture N]\n", stderr);
        return 2;
    }
    int captureIndex = 0;
    if (const auto text = args.option("--capture")) captureIndex = std::atoi(text->c_str());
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
