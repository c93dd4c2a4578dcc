// Renders every case of cases.txt headless and compares it with its golden PNG, through the same reading and
// comparison as `glint test` (snapshot/snapshot_cases.h), one gtest case per snapshot case.
// GLINT_UPDATE_GOLDENS=1 rewrites the goldens from the current code and still fails, so that a golden only
// changes when someone looks at it and commits it on purpose (docs/testing.md).
#include <glint/ImageComparison.h>
#include <glint/ImageFile.h>

#include "snapshot/snapshot_cases.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace glint {

// Names the case in gtest's messages instead of dumping its bytes (found by argument-dependent lookup, so in
// the namespace of SnapshotCase).
void PrintTo(const SnapshotCase& c, std::ostream* out) { *out << c.name; }

namespace {

const std::string& casesPath() {
    static const std::string path = test::sourcePath("tests/snapshots/cases.txt");
    return path;
}

// The plugins the cases import (the meters of samples/plugins/meters), loaded once and given to every case as
// `glint test --plugin` gives them.
const PluginImports& suitePlugins() {
    static const PluginImports plugins = [] {
        PluginImports loaded;
        if (Result<Plugin> meters = Plugin::load(GLINT_METERS_PLUGIN)) loaded.loaded.push_back(meters.value());
        return loaded;
    }();
    return plugins;
}

std::vector<SnapshotCase> readCases() {
    Result<std::vector<SnapshotCase>> cases = readSnapshotCases(casesPath());
    if (!cases) return {};
    for (SnapshotCase& snapshotCase : cases.value()) snapshotCase.request.plugins = suitePlugins();
    return std::move(cases).value();
}

// Every case checked so far, for the report written after the suite.
std::vector<std::pair<SnapshotCase, SnapshotCheck>>& checked() {
    static std::vector<std::pair<SnapshotCase, SnapshotCheck>> all;
    return all;
}

std::string outputFolder() {
    return std::filesystem::path(test::outputPath("snapshots/index.html")).parent_path().string();
}

// Writes test-output/snapshots/index.html after the suite, as glint test does.
class SnapshotReport : public ::testing::Environment {
public:
    void TearDown() override {
        if (checked().empty()) return;
        std::vector<SnapshotCase> cases;
        std::vector<SnapshotCheck> checks;
        for (const auto& [snapshotCase, check] : checked()) {
            cases.push_back(snapshotCase);
            checks.push_back(check);
        }
        Result<std::string> report = writeSnapshotReport(outputFolder(), cases, checks);
        std::printf("snapshot report: %s\n", report ? report.value().c_str() : report.error().c_str());
    }
};
const ::testing::Environment* const kReport = ::testing::AddGlobalTestEnvironment(new SnapshotReport);

TEST(SnapshotCases, TheMetersPluginLoads) {
    const Result<Plugin> meters = Plugin::load(GLINT_METERS_PLUGIN);
    EXPECT_TRUE(meters) << meters.error();
}

TEST(SnapshotCases, FileReads) {
    Result<std::vector<SnapshotCase>> cases = readSnapshotCases(casesPath());
    ASSERT_TRUE(cases) << cases.error();
    EXPECT_FALSE(cases.value().empty());
}

class Snapshot : public ::testing::TestWithParam<SnapshotCase> {};

TEST_P(Snapshot, MatchesGolden) {
    const SnapshotCase& c = GetParam();
    const char* updateVariable = std::getenv("GLINT_UPDATE_GOLDENS");
    const bool update = updateVariable && std::string(updateVariable) == "1";
    const SnapshotCheck check = checkSnapshotCase(c, outputFolder(), update);
    checked().emplace_back(c, check);
    for (const Diagnostic& d : check.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    std::printf("%s on %s: %s%s%s\n", c.name.c_str(), check.backend.c_str(), check.message.c_str(),
                c.toleranceReason.empty() ? "" : "; tolerance: ", c.toleranceReason.c_str());
    if (check.verdict == SnapshotVerdict::updated) {
        FAIL() << "golden updated: " << c.goldenPath << " (look at it, then commit it; this run fails on purpose)";
    }
    EXPECT_TRUE(check.ok()) << c.name << ": " << check.message
                            << (check.diffPath.empty() ? "" : "; look at " + check.actualPath + ", " +
                                                                  check.expectedPath + " and " + check.diffPath);
}

// The comparison must catch a change too small for any one pixel to show: the showcase with its exposure raised by
// 0.05 EV (3.5% more radiance everywhere) fails against its golden under the default tolerance, while the same
// case unmodified passes.
TEST(SnapshotComparison, CatchesAUniformSmallChangeOfExposure) {
    std::vector<SnapshotCase> cases = readCases();
    const auto showcase =
        std::find_if(cases.begin(), cases.end(), [](const SnapshotCase& c) { return c.name == "showcase.default"; });
    ASSERT_NE(showcase, cases.end());
    Result<Rgba8Image> golden = readImage8(showcase->goldenPath);
    ASSERT_TRUE(golden) << golden.error();

    const SnapshotResult unmodified = renderSnapshot(showcase->request);
    ASSERT_TRUE(unmodified.ok()) << unmodified.error;
    const ImageComparison same = compareImages(unmodified.image, golden.value(), showcase->tolerance);
    std::printf("showcase.default as it is: %s\n", same.summary(showcase->tolerance).c_str());
    EXPECT_TRUE(same.passed(showcase->tolerance));

    // The same markup with exposure="0.05" on its <lighting>, written beside the test's outputs (the showcase
    // names no file relative to itself).
    std::ifstream original(showcase->request.uiPath);
    std::string markup((std::istreambuf_iterator<char>(original)), std::istreambuf_iterator<char>());
    const std::string lighting = "<lighting source=\"default\"/>";
    const std::size_t at = markup.find(lighting);
    ASSERT_NE(at, std::string::npos) << showcase->request.uiPath << " no longer has " << lighting;
    markup.replace(at, lighting.size(), "<lighting source=\"default\" exposure=\"0.05\"/>");
    const std::string brighterPath = test::outputPath("snapshots/showcase.plus-0.05ev.xml");
    std::ofstream(brighterPath) << markup;
    SnapshotRequest request = showcase->request;
    request.uiPath = brighterPath;
    const SnapshotResult brighter = renderSnapshot(request);
    for (const Diagnostic& d : brighter.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    ASSERT_TRUE(brighter.ok()) << brighter.error;
    const ImageComparison changed = compareImages(brighter.image, golden.value(), showcase->tolerance);
    std::printf("showcase.default at +0.05 EV: %s\n", changed.summary(showcase->tolerance).c_str());
    EXPECT_FALSE(changed.passed(showcase->tolerance)) << "a uniform 0.05 EV change passed the snapshot comparison";
    EXPECT_LE(changed.failingFraction, showcase->tolerance.maxFailingFraction)
        << "the change is meant to be one that no single pixel shows, caught by the mean alone";
}

INSTANTIATE_TEST_SUITE_P(Cases, Snapshot, ::testing::ValuesIn(readCases()),
                         [](const ::testing::TestParamInfo<SnapshotCase>& caseInfo) {
                             std::string name = caseInfo.param.name;
                             for (char& ch : name) {
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             }
                             return name;
                         });

}  // namespace
}  // namespace glint
