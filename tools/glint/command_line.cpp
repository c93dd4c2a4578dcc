#include "command_line.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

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

namespace {

bool listed(const std::vector<std::string_view>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The splitting itself; a mistake is the error.
Result<ParsedArguments> splitArguments(const CommandSyntax& syntax, const std::vector<std::string>& arguments) {
    ParsedArguments parsed;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.size() < 2 || argument[0] != '-') {
            const std::size_t most = syntax.positionals.size();
            if (parsed.positionals.size() >= most && !(syntax.repeats && most > 0)) {
                return Error{"unexpected argument '" + argument + "'"};
            }
            parsed.positionals.push_back(argument);
            continue;
        }
        const std::size_t equals = argument.starts_with("--") ? argument.find('=') : std::string::npos;
        const std::string name = argument.substr(0, equals);
        if (listed(syntax.flags, name)) {
            if (equals != std::string::npos) return Error{"option '" + name + "' takes no value"};
            parsed.options.emplace_back(name, "");
            continue;
        }
        if (!listed(syntax.valued, name)) return Error{"unknown option '" + name + "'"};
        if (equals != std::string::npos) {
            parsed.options.emplace_back(name, argument.substr(equals + 1));
            continue;
        }
        if (i + 1 >= arguments.size()) return Error{"option '" + name + "' needs a value"};
        parsed.options.emplace_back(name, arguments[++i]);
    }
    if (parsed.positionals.size() < syntax.positionals.size()) {
        return Error{"missing argument " + std::string(syntax.positionals[parsed.positionals.size()])};
    }
    return parsed;
}

}  // namespace

CommandLine readCommandLine(const CommandSyntax& syntax, const std::vector<std::string>& arguments) {
    // A call for help wins over any mistake beside it: the usage is what its author needs then.
    const auto help = [](const std::string& argument) { return argument == "--help" || argument == "-h"; };
    if (std::any_of(arguments.begin(), arguments.end(), help)) {
        std::fwrite(syntax.usage.data(), 1, syntax.usage.size(), stdout);
        return {std::nullopt, 0};
    }
    Result<ParsedArguments> split = splitArguments(syntax, arguments);
    if (!split) return {std::nullopt, usageMistake(syntax, split.error())};
    return {std::move(split).value(), 0};
}

int usageMistake(const CommandSyntax& syntax, const std::string& what) {
    const std::string name(syntax.name);
    const std::string_view synopsis = syntax.usage.substr(0, syntax.usage.find('\n'));
    std::fprintf(stderr, "glint %s: %s\n%.*s\nglint %s --help says more\n", name.c_str(), what.c_str(),
                 static_cast<int>(synopsis.size()), synopsis.data(), name.c_str());
    return 2;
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

Result<int> parseCount(std::string_view option, std::string_view text, int least, int most) {
    const std::optional<int> count = parseInt(text);
    if (!count || *count < least || *count > most) {
        return Error{std::string(option) + " '" + std::string(text) + "' is not a number in " + std::to_string(least) +
                     ".." + std::to_string(most)};
    }
    return *count;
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
        if (name == "--data") request.data.push_back(value);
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
