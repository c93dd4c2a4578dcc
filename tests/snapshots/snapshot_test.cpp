// Renders every case of cases.txt headless and compares it with its golden PNG.
// GLINT_UPDATE_GOLDENS=1 rewrites the goldens from the current code and still fails, so that a golden only
// changes when someone looks at it and commits it on purpose (docs/testing.md).
#include <glint/ImageComparison.h>
#include <glint/ImageFile.h>

#include "snapshot/snapshot.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace glint {
namespace {

struct SnapshotCase {
    std::string name;
    std::string uiPath;
    std::string environment;
    YawPitchRollDegrees orientation;
    std::vector<std::string> actions;
    std::optional<double> time;  // the ACTIONS column's time:T: the frame T seconds after the actions
    ImageTolerance tolerance;
    std::string toleranceReason;
    std::string formatError;  // what is wrong with the case's line, or empty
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
    for (int lineNumber = 1; std::getline(file, line); ++lineNumber) {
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
            for (std::string action; actions >> action;) {
                if (action.starts_with("time:")) {
                    c.time = std::stod(action.substr(5));
                } else {
                    c.actions.push_back(action);
                }
            }
        }
        if (fields.size() == 9) {
            c.tolerance.maxChannelDifference = std::stoi(fields[5]);
            c.tolerance.maxFailingFraction = std::stod(fields[6]);
            c.tolerance.maxMeanDifference = std::stod(fields[7]);
            c.toleranceReason = fields[8];
        } else if (fields.size() != 5) {
            c.formatError = "tests/snapshots/cases.txt:" + std::to_string(lineNumber) + ": " +
                            std::to_string(fields.size()) +
                            " columns; a case has 5, or 9 with MAX-DIFF | MAX-FRACTION | MAX-MEAN | REASON";
        }
        cases.push_back(std::move(c));
    }
    return cases;
}

// One row of the HTML report: every case, passing or not, with its three images.
struct ReportRow {
    std::string name, actual, expected, diff, summary;
    bool passed = false;
};
std::vector<ReportRow>& reportRows() {
    static std::vector<ReportRow> rows;
    return rows;
}

// Writes test-output/snapshots/index.html after the suite: actual, expected and diff side by side for every case,
// so a person can look at the whole suite at once.
class SnapshotReport : public ::testing::Environment {
public:
    void TearDown() override {
        if (reportRows().empty()) return;
        const std::string path = test::outputPath("snapshots/index.html");
        std::ofstream html(path);
        html << "<!doctype html><meta charset=\"utf-8\"><title>Glint snapshots</title>\n"
                "<style>body{font:14px sans-serif;background:#222;color:#ddd}img{max-width:32vw;margin:2px}"
                ".fail{color:#f66}.pass{color:#6d6}td{vertical-align:top}</style>\n"
                "<h1>Glint snapshot tests</h1><p>actual | expected (golden) | difference (x8, failing pixels magenta)</p>"
                "<table>\n";
        for (const ReportRow& row : reportRows()) {
            html << "<tr><td colspan=3><h3 class=\"" << (row.passed ? "pass" : "fail") << "\">" << row.name << " — "
                 << (row.passed ? "pass" : "FAIL") << "</h3>" << row.summary << "</td></tr><tr>";
            for (const std::string& image : {row.actual, row.expected, row.diff}) {
                html << "<td>" << (image.empty() ? "(none)" : "<img src=\"file://" + image + "\">") << "</td>";
            }
            html << "</tr>\n";
        }
        html << "</table>\n";
        std::printf("snapshot report: %s\n", path.c_str());
    }
};
const ::testing::Environment* const kReport = ::testing::AddGlobalTestEnvironment(new SnapshotReport);

// Source strings name files relative to the repository: `virtual:assets/probes/x.hdr` becomes an absolute path.
std::string resolveEnvironment(const std::string& spec) {
    if (spec == "default" || spec == "area-light") return spec;  // the built-in environments
    for (const char* scheme : {"virtual:", "frames:", "video:"}) {
        if (spec.rfind(scheme, 0) == 0) return scheme + test::sourcePath(spec.substr(std::strlen(scheme)));
    }
    return test::sourcePath(spec);
}

SnapshotRequest requestFor(const SnapshotCase& c) {
    SnapshotRequest request;
    request.uiPath = test::sourcePath(c.uiPath);
    request.environment = resolveEnvironment(c.environment);
    request.orientation = c.orientation;
    request.actions = c.actions;
    request.time = c.time;
    return request;
}

// Names the case in gtest's messages instead of dumping its bytes.
void PrintTo(const SnapshotCase& c, std::ostream* out) { *out << c.name; }

class Snapshot : public ::testing::TestWithParam<SnapshotCase> {};

TEST_P(Snapshot, MatchesGolden) {
    const SnapshotCase& c = GetParam();
    ASSERT_TRUE(c.formatError.empty()) << c.formatError;
    const SnapshotResult result = renderSnapshot(requestFor(c));
    for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    ASSERT_TRUE(result.ok()) << result.error;

    const std::string goldenPath = test::sourcePath("tests/snapshots/goldens/" + c.name + ".png");
    const std::string actualPath = test::outputPath("snapshots/" + c.name + ".actual.png");
    ASSERT_TRUE(writePng(result.image, actualPath));
    if (const char* update = std::getenv("GLINT_UPDATE_GOLDENS"); update && std::string(update) == "1") {
        ASSERT_TRUE(writePng(result.image, goldenPath));
        FAIL() << "golden updated: " << goldenPath << " (look at it, then commit it; this run fails on purpose)";
    }
    Result<Rgba8Image> golden = readImage8(goldenPath);
    ASSERT_TRUE(golden) << golden.error() << " (run with GLINT_UPDATE_GOLDENS=1 to create it)";

    const ImageComparison comparison = compareImages(result.image, golden.value(), c.tolerance);
    const std::string diffPath = test::outputPath("snapshots/" + c.name + ".diff.png");
    if (comparison.sameSize) writePng(comparison.diff, diffPath);
    const std::string summary = comparison.summary(c.tolerance);
    reportRows().push_back({c.name, actualPath, goldenPath, comparison.sameSize ? diffPath : std::string(), summary,
                            comparison.passed(c.tolerance)});
    std::printf("%s on %s: %s%s%s\n", c.name.c_str(), result.backend.c_str(), summary.c_str(),
                c.toleranceReason.empty() ? "" : "; tolerance: ", c.toleranceReason.c_str());
    if (!comparison.passed(c.tolerance)) {
        const std::string expectedPath = test::outputPath("snapshots/" + c.name + ".expected.png");
        writePng(golden.value(), expectedPath);
        FAIL() << c.name << " differs from its golden" << (comparison.sameSize ? "" : " (different size)")
               << ": look at " << actualPath << ", " << expectedPath << " and " << diffPath;
    }
}

// The comparison must catch a change too small for any one pixel to show: the showcase with its exposure raised by
// 0.05 EV (3.5% more radiance everywhere) fails against its golden under the default tolerance, while the same
// case unmodified passes.
TEST(SnapshotComparison, CatchesAUniformSmallChangeOfExposure) {
    std::vector<SnapshotCase> cases = readCases();
    const auto showcase =
        std::find_if(cases.begin(), cases.end(), [](const SnapshotCase& c) { return c.name == "showcase.default"; });
    ASSERT_NE(showcase, cases.end());
    Result<Rgba8Image> golden = readImage8(test::sourcePath("tests/snapshots/goldens/showcase.default.png"));
    ASSERT_TRUE(golden) << golden.error();

    const SnapshotResult unmodified = renderSnapshot(requestFor(*showcase));
    ASSERT_TRUE(unmodified.ok()) << unmodified.error;
    const ImageComparison same = compareImages(unmodified.image, golden.value(), showcase->tolerance);
    std::printf("showcase.default as it is: %s\n", same.summary(showcase->tolerance).c_str());
    EXPECT_TRUE(same.passed(showcase->tolerance));

    // The same markup with exposure="0.05" on its <lighting>, written beside the test's outputs (the showcase
    // names no file relative to itself).
    std::ifstream original(test::sourcePath(showcase->uiPath));
    std::string markup((std::istreambuf_iterator<char>(original)), std::istreambuf_iterator<char>());
    const std::string lighting = "<lighting source=\"default\"/>";
    const std::size_t at = markup.find(lighting);
    ASSERT_NE(at, std::string::npos) << showcase->uiPath << " no longer has " << lighting;
    markup.replace(at, lighting.size(), "<lighting source=\"default\" exposure=\"0.05\"/>");
    const std::string brighterPath = test::outputPath("snapshots/showcase.plus-0.05ev.xml");
    std::ofstream(brighterPath) << markup;
    SnapshotRequest request = requestFor(*showcase);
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
