#pragma once
// Option parsing shared by the glint subcommands. Every bad option is reported by name.
#include <glint/Orientation.h>
#include <glint/RenderBackend.h>
#include <glint/Result.h>

#include "snapshot/snapshot.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint::cli {

// Splits arguments into positionals and "--name value" / "-o value" options; `valued` lists the options
// that take a value, `flags` those that take none (recorded with an empty value). An unknown option is an error.
struct ParsedArguments {
    std::vector<std::string> positionals;
    std::vector<std::pair<std::string, std::string>> options;
    std::optional<std::string> option(std::string_view name) const;
};
Result<ParsedArguments> parseArguments(const std::vector<std::string>& arguments,
                                       const std::vector<std::string_view>& valued,
                                       const std::vector<std::string_view>& flags = {});

// "WxH", each 1..16384.
Result<PixelSize> parseSize(std::string_view text);
// A device pixel ratio for --scale: a number from 0.25 to 8.
Result<float> parseScale(std::string_view text);
// "yaw,pitch,roll" in degrees.
Result<YawPitchRollDegrees> parseOrientation(std::string_view text);

// What snap and bench read alike: the UI file (the one positional), --env, --size, --scale and each --action in
// order.
Result<SnapshotRequest> sceneRequest(const ParsedArguments& args);

}  // namespace glint::cli
