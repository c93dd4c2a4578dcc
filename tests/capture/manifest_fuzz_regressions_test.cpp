// Replays what manifest_fuzz once broke (tests/fuzz/regressions/manifest) and its seeds
// (tests/fuzz/corpus/manifest) through the fuzzer's own checks (tests/fuzz/manifest_fuzz_body.h), in every build.
#include "tests/fuzz/manifest_fuzz_body.h"
#include "fuzz_inputs.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(ManifestFuzzRegressions, KeptInputsPassTheFuzzersChecks) {
    const std::vector<test::FuzzInput> regressions = test::fuzzInputs("tests/fuzz/regressions/manifest");
    for (const test::FuzzInput& input : regressions) {
        SCOPED_TRACE(input.name);
        fuzz::fuzzManifestOnce(input.bytes);
    }
    std::printf("replayed %zu regression inputs\n", regressions.size());
    EXPECT_GE(regressions.size(), 1u);
}

// OpenCV's YAML parser never returned on these (found by fuzzing); the YAML reader says where they go wrong.
TEST(ManifestFuzzRegressions, YamlThatHungOpenCvIsAnErrorWithItsPlace) {
    for (const test::FuzzInput& input : test::fuzzInputs("tests/fuzz/regressions/manifest")) {
        if (input.name.find("hung-opencv") == std::string::npos) continue;
        const Result<capture::FrameManifest> manifest = capture::parseFrameManifest(input.bytes, input.name);
        ASSERT_FALSE(manifest.ok()) << input.name;
        std::printf("%s\n", manifest.error().c_str());
        EXPECT_NE(manifest.error().find("manifest '" + input.name + "'"), std::string::npos);
    }
}

// The seeds are valid manifests (the shipped sets' among them) in each format FileStorage reads.
TEST(ManifestFuzzRegressions, EverySeedIsAManifest) {
    const std::vector<test::FuzzInput> seeds = test::fuzzInputs("tests/fuzz/corpus/manifest");
    for (const test::FuzzInput& seed : seeds) {
        SCOPED_TRACE(seed.name);
        fuzz::fuzzManifestOnce(seed.bytes);
        const Result<capture::FrameManifest> manifest = capture::parseFrameManifest(seed.bytes, seed.name);
        EXPECT_TRUE(manifest.ok()) << (manifest.ok() ? "" : manifest.error());
    }
    EXPECT_GE(seeds.size(), 3u);
}

}  // namespace
}  // namespace glint
