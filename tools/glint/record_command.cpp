// glint record SOURCE -o DIR [--count N]: writes a recorded frame set (frames:DIR) from any camera source.
#include "capture_commands.h"
#include "command_line.h"

#include "capture/frame_set.h"

#include <cstdio>
#include <cstdlib>

namespace glint::cli {

int recordCommand(const std::vector<std::string>& arguments) {
    Result<ParsedArguments> parsed = parseArguments(arguments, {"-o", "--output", "--count", "--profile"});
    if (!parsed) {
        std::fprintf(stderr, "glint record: %s\n", parsed.error().c_str());
        return 2;
    }
    const ParsedArguments& args = parsed.value();
    const std::optional<std::string> output = args.option("-o") ? args.option("-o") : args.option("--output");
    if (args.positionals.size() != 1 || !output) {
        std::fputs("usage: glint record SOURCE -o DIR [--count N] [--profile FILE]\n", stderr);
        return 2;
    }
    int count = 1;
    if (const auto text = args.option("--count")) {
        char* end = nullptr;
        const long value = std::strtol(text->c_str(), &end, 10);
        if (*end != '\0' || value < 1 || value > 100000) {
            std::fprintf(stderr, "glint record: --count %s is not a number in 1..100000\n", text->c_str());
            return 2;
        }
        count = static_cast<int>(value);
    }
    Result<std::unique_ptr<capture::RigSource>> source = capture::openRigSource(args.positionals.front());
    if (!source) {
        std::fprintf(stderr, "glint record: %s\n", source.error().c_str());
        return 1;
    }
    Result<int> written = capture::recordFrameSet(*source.value(), *output, count, args.option("--profile").value_or(""));
    if (!written) {
        std::fprintf(stderr, "glint record: %s\n", written.error().c_str());
        return 1;
    }
    std::printf("wrote %d capture%s from %s to %s\n", written.value(), written.value() == 1 ? "" : "s",
                source.value()->describe().c_str(), output->c_str());
    return 0;
}

}  // namespace glint::cli
