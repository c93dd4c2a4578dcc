// Renders every case of cases.txt headless and compares it with its golden PNG.
// GLINT_UPDATE_GOLDENS=1 rewrites the goldens from the current code and still fails, so that a golden only
// changes when someone looks at it and commits it on purpose (docs/testing.md).
#include "io/png_image.h"
#include "snapshot/image_compare.h"
#include "snapshot/snapshot.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace glint {
namespace {

struct SnapshotCase {
    std::string name;
    std::string uiPath;
    std::string environment;
    YawPitchRollDegrees orientation;
    std::vector<std::string> actions;
    ImageTolerance tolerance;
    std::string toleranceReason;
};

std::string trim(const std::string& text) {
    const std::size_t start = text.find_first_not_of(" \t");
    const std::size_t end = text.find_last_not_of(" \t\r");
    return start == std::string::npos ? std::string() : text.substr(start, end - start + 1);
}

std::vector<SnapshotCase> readCases() {
    std::vector<SnapshotCase> cases;
    std::ifstream file(test::sourcePath("tests/snapshots/cases.txt"));
    std::string line;
    while (std::getline(file, line)) {
        if (trim(line).empty() || trim(line)[0] == '#') continue;
        std::vector<std::string> fields;
        std::istringstream columns(line);
        for (std::string field; std::getline(columns, field, '|');) fields.push_back(trim(field));
        SnapshotCase c;
        c.name = fields.at(0);
        c.uiPath = fields.at(1);
        c.environment = fields.at(2);
        std::sscanf(fields.at(3).c_str(), "%f,%f,%f", &c.orientation.yaw, &c.orientation.pitch, &c.orientation.roll);
        if (fields.size() >= 5 && fields[4] != "-") {
            std::istringstream actions(fields[4]);
            for (std::string action; actions >> action;) c.actions.push_back(action);
        }
        if (fields.size() >= 8) {
            c.tolerance.maxChannelDifference = std::stoi(fields[5]);
            c.tolerance.maxFailingFraction = std::stod(fields[6]);
            c.toleranceReason = fields[7];
        }
        cases.push_back(std::move(c));
    }
    return cases;
}

// Names the case in gtest's messages instead of dumping its bytes.
void PrintTo(const SnapshotCase& c, std::ostream* out) { *out << c.name; }

class Snapshot : public ::testing::TestWithParam<SnapshotCase> {};

TEST_P(Snapshot, MatchesGolden) {
    const SnapshotCase& c = GetParam();
    SnapshotRequest request;
    request.uiPath = test::sourcePath(c.uiPath);
    request.environment = c.environment == "default" ? c.environment : test::sourcePath(c.environment);
    request.orientation = c.orientation;
    request.actions = c.actions;
    const SnapshotResult result = renderSnapshot(request);
    for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    ASSERT_TRUE(result.ok()) << result.error;

    const std::string goldenPath = test::sourcePath("tests/snapshots/goldens/" + c.name + ".png");
    const std::string actualPath = test::outputPath("snapshots/" + c.name + ".actual.png");
    ASSERT_TRUE(writePng(actualPath, result.image));
    if (const char* update = std::getenv("GLINT_UPDATE_GOLDENS"); update && std::string(update) == "1") {
        ASSERT_TRUE(writePng(goldenPath, result.image));
        FAIL() << "golden updated: " << goldenPath << " (look at it, then commit it; this run fails on purpose)";
    }
    Result<Rgba8Image> golden = readImage8(goldenPath);
    ASSERT_TRUE(golden) << golden.error() << " (run with GLINT_UPDATE_GOLDENS=1 to create it)";

    const ImageComparison comparison = compareImages(result.image, golden.value(), c.tolerance);
    std::printf("%s on %s: largest difference %d/255, %.4f%% of pixels over %d/255 (allowed %.4f%%)%s%s\n",
                c.name.c_str(), result.backend.c_str(), comparison.largestDifference,
                100.0 * comparison.failingFraction, c.tolerance.maxChannelDifference,
                100.0 * c.tolerance.maxFailingFraction, c.toleranceReason.empty() ? "" : "; tolerance: ",
                c.toleranceReason.c_str());
    if (!comparison.passed(c.tolerance)) {
        const std::string expectedPath = test::outputPath("snapshots/" + c.name + ".expected.png");
        const std::string diffPath = test::outputPath("snapshots/" + c.name + ".diff.png");
        writePng(expectedPath, golden.value());
        if (comparison.sameSize) writePng(diffPath, comparison.diff);
        FAIL() << c.name << " differs from its golden" << (comparison.sameSize ? "" : " (different size)")
               << ": look at " << actualPath << ", " << expectedPath << " and " << diffPath;
    }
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
