// Replays every input the fuzzer once broke (tests/fuzz/regressions) and every seed of its corpus through the
// same checks the fuzzer runs (tests/fuzz/markup_fuzz_body.h): no crash, diagnostics inside their file,
// formatting idempotent.
#include "tests/fuzz/markup_fuzz_body.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint {
namespace {

int replayFolder(const std::string& folder) {
    int replayed = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath(folder))) {
        if (entry.path().extension() == ".md") continue;
        std::ifstream file(entry.path(), std::ios::binary);
        std::ostringstream text;
        text << file.rdbuf();
        SCOPED_TRACE(entry.path().string());
        fuzz::fuzzMarkupOnce(text.str());
        ++replayed;
    }
    return replayed;
}

// The regressions folder holds what the fuzzer once broke (empty while it has found nothing); the seeds are
// the corpus it starts from. Both must pass its checks in every build, not only in the clang fuzz build.
TEST(FuzzRegressions, KeptInputsAndEverySeedPassTheFuzzersChecks) {
    const int regressions = replayFolder("tests/fuzz/regressions");
    const int seeds = replayFolder("tests/fuzz/corpus");
    std::printf("replayed %d regression inputs and %d seeds\n", regressions, seeds);
    EXPECT_GE(seeds, 40);
}

}  // namespace
}  // namespace glint
