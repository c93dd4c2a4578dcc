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

TEST(FuzzRegressions, KeptCrashingInputsNowPassTheFuzzersChecks) {
    const int replayed = replayFolder("tests/fuzz/regressions");
    std::printf("regression inputs replayed: %d\n", replayed);
}

TEST(FuzzRegressions, EverySeedPassesTheFuzzersChecks) {
    const int replayed = replayFolder("tests/fuzz/corpus");
    std::printf("seeds replayed: %d\n", replayed);
    EXPECT_GE(replayed, 40);
}

}  // namespace
}  // namespace glint
