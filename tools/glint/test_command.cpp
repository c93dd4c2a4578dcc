#include "command_line.h"
#include "commands.h"
#include "plugin_options.h"
#include "snapshot/snapshot_cases.h"

#include <fnmatch.h>

#include <cstdio>

namespace glint::cli {
namespace {

const std::string kTestUsage =
    "usage: glint test CASES [--update] [--filter PATTERN] [--output DIR]\n"
    "  render each case of a cases file and compare it with its golden (docs/testing.md)\n"
    "  --update                   write each frame as its golden instead, and say which changed\n"
    "  --filter PATTERN           only the cases whose name matches PATTERN ('*' any text, '?' one\n"
    "                             character)\n"
    "  --output DIR               where the actual, expected and difference PNGs and index.html go\n"
    "                             (default: snapshot-report)\n" +
    std::string(kPluginUsage);

const CommandSyntax kTest{
    .name = "test",
    .usage = kTestUsage,
    .valued = withPluginOptions({"--filter", "--output"}, kPluginValued),
    .flags = withPluginOptions({"--update"}, kPluginFlags),
    .positionals = {"CASES"},
};

const char* verdictWord(SnapshotVerdict verdict) {
    switch (verdict) {
    case SnapshotVerdict::passed: return "pass";
    case SnapshotVerdict::updated: return "updated";
    case SnapshotVerdict::unchanged: return "same";
    default: return "FAIL";
    }
}

}  // namespace

int testCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kTest, arguments);
    if (!line.arguments) return line.exitStatus;
    const ParsedArguments& args = *line.arguments;
    const std::string& casesPath = args.positionals.at(0);
    const bool update = args.option("--update").has_value();
    const std::string outputFolder = args.option("--output").value_or("snapshot-report");

    Result<std::vector<SnapshotCase>> read = readSnapshotCases(casesPath);
    if (!read) {
        std::fprintf(stderr, "glint test: %s\n", read.error().c_str());
        return 2;
    }
    Result<PluginImports> plugins = readPluginOptions("test", args);
    if (!plugins) {
        std::fprintf(stderr, "glint test: %s\n", plugins.error().c_str());
        return 1;
    }
    std::vector<SnapshotCase> cases;
    for (SnapshotCase& snapshotCase : read.value()) {
        snapshotCase.request.plugins = plugins.value();
        const std::optional<std::string> filter = args.option("--filter");
        if (!filter || fnmatch(filter->c_str(), snapshotCase.name.c_str(), 0) == 0) {
            cases.push_back(std::move(snapshotCase));
        }
    }
    if (cases.empty()) {
        std::fprintf(stderr, "glint test: no case of %s matches --filter '%s'\n", casesPath.c_str(),
                     args.option("--filter").value_or("").c_str());
        return 1;
    }

    std::vector<SnapshotCheck> checks;
    int failed = 0, updated = 0, unchanged = 0;
    for (const SnapshotCase& snapshotCase : cases) {
        SnapshotCheck check = checkSnapshotCase(snapshotCase, outputFolder, update);
        for (const Diagnostic& diagnostic : check.diagnostics) {
            std::fputs(formatDiagnostic(diagnostic).c_str(), stdout);
        }
        std::printf("%-7s %s: %s\n", verdictWord(check.verdict), snapshotCase.name.c_str(), check.message.c_str());
        failed += check.ok() ? 0 : 1;
        updated += check.verdict == SnapshotVerdict::updated ? 1 : 0;
        unchanged += check.verdict == SnapshotVerdict::unchanged ? 1 : 0;
        checks.push_back(std::move(check));
    }
    if (update) {
        std::printf("%d updated, %d already identical, %d failed\n", updated, unchanged, failed);
        return failed == 0 ? 0 : 1;
    }
    Result<std::string> report = writeSnapshotReport(outputFolder, cases, checks);
    std::printf("%d passed, %d failed\n", static_cast<int>(cases.size()) - failed, failed);
    if (!report) {
        std::fprintf(stderr, "glint test: %s\n", report.error().c_str());
        return 1;
    }
    if (failed > 0) std::printf("report: %s\n", report.value().c_str());
    return failed == 0 ? 0 : 1;
}

}  // namespace glint::cli
