#include "command_line.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace glint::cli {
namespace {

std::optional<float> parseFloat(std::string_view text) {
    float value = 0.0f;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<int> parseInt(std::string_view text) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
    return value;
}

}  // namespace

std::optional<std::string> ParsedArguments::option(std::string_view name) const {
    for (const auto& [key, value] : options) {
        if (key == name) return value;
    }
    return std::nullopt;
}

Result<ParsedArguments> parseArguments(const std::vector<std::string>& arguments,
                                       const std::vector<std::string_view>& valued,
                                       const std::vector<std::string_view>& flags) {
    ParsedArguments parsed;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.size() < 2 || argument[0] != '-') {
            parsed.positionals.push_back(argument);
            continue;
        }
        if (std::find(flags.begin(), flags.end(), argument) != flags.end()) {
            parsed.options.emplace_back(argument, "");
            continue;
        }
        if (std::find(valued.begin(), valued.end(), argument) == valued.end()) {
            return Error{"unknown option '" + argument + "'"};
        }
        if (i + 1 >= arguments.size()) return Error{"option '" + argument + "' needs a value"};
        parsed.options.emplace_back(argument, arguments[++i]);
    }
    return parsed;
}

Result<PixelSize> parseSize(std::string_view text) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return Error{"--size '" + std::string(text) + "' is not WIDTHxHEIGHT"};
    const std::optional<int> width = parseInt(text.substr(0, x));
    const std::optional<int> height = parseInt(text.substr(x + 1));
    if (!width || !height) return Error{"--size '" + std::string(text) + "' is not WIDTHxHEIGHT"};
    if (*width < 1 || *height < 1 || *width > 16384 || *height > 16384) {
        return Error{"--size '" + std::string(text) + "' is outside 1x1..16384x16384"};
    }
    return PixelSize{*width, *height};
}

Result<float> parseScale(std::string_view text) {
    const std::optional<float> scale = parseFloat(text);
    if (!scale) return Error{"--scale '" + std::string(text) + "' is not a number"};
    if (*scale < 0.25f || *scale > 8.0f) return Error{"--scale '" + std::string(text) + "' is outside 0.25..8"};
    return *scale;
}

Result<YawPitchRollDegrees> parseOrientation(std::string_view text) {
    float angles[3] = {};
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = text.find(',', start);
        const bool last = i == 2;
        if (last != (comma == std::string_view::npos)) {
            return Error{"--orientation '" + std::string(text) + "' is not YAW,PITCH,ROLL in degrees"};
        }
        const std::optional<float> angle = parseFloat(text.substr(start, last ? text.npos : comma - start));
        if (!angle) return Error{"--orientation '" + std::string(text) + "' is not YAW,PITCH,ROLL in degrees"};
        angles[i] = *angle;
        start = comma + 1;
    }
    return YawPitchRollDegrees{angles[0], angles[1], angles[2]};
}

Result<SnapshotRequest> sceneRequest(const ParsedArguments& args) {
    SnapshotRequest request;
    request.uiPath = args.positionals.front();
    request.environment = args.option("--env");
    for (const auto& [name, value] : args.options) {
        if (name == "--action") request.actions.push_back(value);
    }
    if (const auto size = args.option("--size")) {
        Result<PixelSize> parsedSize = parseSize(*size);
        if (!parsedSize) return parsedSize.failure();
        request.size = parsedSize.value();
    }
    if (const auto scale = args.option("--scale")) {
        Result<float> parsedScale = parseScale(*scale);
        if (!parsedScale) return parsedScale.failure();
        request.scale = parsedScale.value();
    }
    return request;
}

}  // namespace glint::cli
