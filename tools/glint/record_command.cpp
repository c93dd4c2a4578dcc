// glint record SOURCE -o DIR [--count N]: writes a recorded frame set (frames:DIR) from any camera source.
#include "capture_commands.h"
#include "command_line.h"

#include "capture/frame_set.h"

#include <cstdio>

namespace glint::cli {
namespace {

const CommandSyntax kRecord{
    .name = "record",
    .usage = "usage: glint record SOURCE -o DIR [options]\n"
             "  record camera frames (frames:DIR) from a camera source\n"
             "  --count N       how many captures, 1..100000 (default 1)\n"
             "  --profile FILE  the camera response profile to record with the frames\n",
    .valued = {"-o", "--output", "--count", "--profile"},
    .positionals = {"SOURCE"},
};

}  // namespace

int recordCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kRecord, arguments);
    if (!line.arguments) return line.exitStatus;
    const ParsedArguments& args = *line.arguments;
    const std::optional<std::string> output = args.option("-o") ? args.option("-o") : args.option("--output");
    if (!output) return usageMistake(kRecord, "missing option -o DIR");
    int count = 1;
    if (const auto text = args.option("--count")) {
        const Result<int> read = parseCount("--count", *text, 1, 100000);
        if (!read) return usageMistake(kRecord, read.error());
        count = read.value();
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
