// Replays every input the fuzzer once broke (tests/fuzz/regressions/markup) and every seed of its corpus through
// the same checks the fuzzer runs (tests/fuzz/markup_fuzz_body.h): no crash, diagnostics inside their file,
// formatting idempotent.
#include "tests/fuzz/markup_fuzz_body.h"
#include "fuzz_inputs.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

// The regressions are what the fuzzer once broke (none while it has found nothing); the seeds are the corpus it
// starts from. Both must pass its checks in every build, not only in the clang fuzz build.
TEST(FuzzRegressions, KeptInputsAndEverySeedPassTheFuzzersChecks) {
    const std::vector<test::FuzzInput> regressions = test::fuzzInputs("tests/fuzz/regressions/markup");
    const std::vector<test::FuzzInput> seeds = test::fuzzInputs("tests/fuzz/corpus/markup");
    for (const std::vector<test::FuzzInput>* inputs : {&regressions, &seeds}) {
        for (const test::FuzzInput& input : *inputs) {
            SCOPED_TRACE(input.name);
            fuzz::fuzzMarkupOnce(input.bytes);
        }
    }
    std::printf("replayed %zu regression inputs and %zu seeds\n", regressions.size(), seeds.size());
    EXPECT_GE(seeds.size(), 40u);
}

}  // namespace
}  // namespace glint
