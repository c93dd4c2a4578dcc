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

// What one command takes: the usage it prints for --help (whole lines; the first, the synopsis, also follows a
// usage mistake), the options that take a value, those that take none, and the positionals (named as the usage
// names them, the last one repeatable when `repeats`).
struct CommandSyntax {
    std::string_view name;  // "snap": messages start "glint snap: "
    std::string_view usage;
    std::vector<std::string_view> valued;
    std::vector<std::string_view> flags = {};
    std::vector<std::string_view> positionals = {};
    bool repeats = false;
};

// A command's arguments: positionals in order, options as given (flags with an empty value).
struct ParsedArguments {
    std::vector<std::string> positionals;
    std::vector<std::pair<std::string, std::string>> options;
    std::optional<std::string> option(std::string_view name) const;
};

// Reads `arguments` by `syntax`: "--name value", "--name=value" and "-o value" options, flags and positionals.
// Nothing to run comes back when --help (or -h) printed the usage to stdout (exit 0), or when a mistake did:
// an unknown option, a missing value, a stray or a missing argument, printed to stderr as "glint NAME: what", the
// usage's first line and a pointer to --help (exit 2). The command returns `exitStatus` then.
struct CommandLine {
    std::optional<ParsedArguments> arguments;
    int exitStatus = 0;
};
CommandLine readCommandLine(const CommandSyntax& syntax, const std::vector<std::string>& arguments);
// Reports a usage mistake the command finds itself (a missing -o) as readCommandLine does; returns 2.
int usageMistake(const CommandSyntax& syntax, const std::string& what);

// "WxH", each 1..16384.
Result<PixelSize> parseSize(std::string_view text);
// A whole number from `least` to `most` given to `option` ("--frames"): what --frames, --count, --levels and
// --capture take.
Result<int> parseCount(std::string_view option, std::string_view text, int least, int most);
// A device pixel ratio for --scale: a number from 0.25 to 8.
Result<float> parseScale(std::string_view text);
// "yaw,pitch,roll" in degrees.
Result<YawPitchRollDegrees> parseOrientation(std::string_view text);

// What snap and bench read alike: the UI file (the one positional), --env, --size, --scale, and each --data and
// --action in order.
Result<SnapshotRequest> sceneRequest(const ParsedArguments& args);

}  // namespace glint::cli
