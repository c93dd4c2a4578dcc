// Replays what profile_fuzz once broke (tests/fuzz/regressions/profile) and its seeds (tests/fuzz/corpus/profile)
// through the fuzzer's own checks (tests/fuzz/profile_fuzz_body.h), in every build.
#include "tests/fuzz/profile_fuzz_body.h"
#include "fuzz_inputs.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(ProfileFuzzRegressions, KeptInputsPassTheFuzzersChecks) {
    const std::vector<test::FuzzInput> regressions = test::fuzzInputs("tests/fuzz/regressions/profile");
    for (const test::FuzzInput& input : regressions) {
        SCOPED_TRACE(input.name);
        fuzz::fuzzProfileOnce(input.bytes);
    }
    std::printf("replayed %zu regression inputs\n", regressions.size());
    EXPECT_GE(regressions.size(), 1u);
}

// The seeds are valid profiles in each format FileStorage reads, so the fuzzer starts from the full layout.
TEST(ProfileFuzzRegressions, EverySeedIsAProfile) {
    const std::vector<test::FuzzInput> seeds = test::fuzzInputs("tests/fuzz/corpus/profile");
    for (const test::FuzzInput& seed : seeds) {
        SCOPED_TRACE(seed.name);
        fuzz::fuzzProfileOnce(seed.bytes);
        const Result<camera::ResponseProfile> profile = camera::parseResponseProfile(seed.bytes, seed.name);
        EXPECT_TRUE(profile.ok()) << (profile.ok() ? "" : profile.error());
    }
    EXPECT_GE(seeds.size(), 3u);
}

}  // namespace
}  // namespace glint
