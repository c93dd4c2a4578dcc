// Replays what image_fuzz once broke (tests/fuzz/regressions/image) and its seeds (tests/fuzz/corpus/image)
// through the fuzzer's own checks (tests/fuzz/image_fuzz_body.h), in every build.
#include "tests/fuzz/image_fuzz_body.h"
#include "fuzz_inputs.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

std::span<const std::uint8_t> bytesOf(const test::FuzzInput& input) {
    return {reinterpret_cast<const std::uint8_t*>(input.bytes.data()), input.bytes.size()};
}

TEST(ImageFuzzRegressions, KeptInputsPassTheFuzzersChecks) {
    const std::vector<test::FuzzInput> regressions = test::fuzzInputs("tests/fuzz/regressions/image");
    for (const test::FuzzInput& input : regressions) {
        SCOPED_TRACE(input.name);
        fuzz::fuzzImageOnce(bytesOf(input));
    }
    std::printf("replayed %zu regression inputs\n", regressions.size());
}

// The seeds are small valid files of every kind the loader reads, so the fuzzer starts inside each decoder; the
// ones named nan-* hold a NaN on purpose, for the error path.
TEST(ImageFuzzRegressions, EverySeedPassesTheChecksAndDecodesUnlessMadeToFail) {
    const std::vector<test::FuzzInput> seeds = test::fuzzInputs("tests/fuzz/corpus/image");
    for (const test::FuzzInput& seed : seeds) {
        SCOPED_TRACE(seed.name);
        fuzz::fuzzImageOnce(bytesOf(seed));
        const Result<RadianceImage> decoded = decodeEnvironmentImage(bytesOf(seed), seed.name);
        EXPECT_EQ(decoded.ok(), seed.name.rfind("nan-", 0) != 0) << (decoded.ok() ? "" : decoded.error());
    }
    EXPECT_GE(seeds.size(), 15u);
}

}  // namespace
}  // namespace glint
