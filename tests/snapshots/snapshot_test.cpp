// Renders every case of cases.txt headless and compares it with its golden PNG.
// GLINT_UPDATE_GOLDENS=1 rewrites the goldens from the current code and still fails, so that a golden only
// changes when someone looks at it and commits it on purpose (docs/testing.md).
#include "io/png_image.h"
#include "snapshot/image_compare.h"
#include "snapshot/snapshot.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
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

// Names the case in gtest's messages instead of dumping its bytes.
void PrintTo(const SnapshotCase& c, std::ostream* out) { *out << c.name; }

class Snapshot : public ::testing::TestWithParam<SnapshotCase> {};

TEST_P(Snapshot, MatchesGolden) {
    const SnapshotCase& c = GetParam();
    SnapshotRequest request;
    request.uiPath = test::sourcePath(c.uiPath);
    request.environment = resolveEnvironment(c.environment);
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
    const std::string diffPath = test::outputPath("snapshots/" + c.name + ".diff.png");
    if (comparison.sameSize) writePng(diffPath, comparison.diff);
    char summary[256];
    std::snprintf(summary, sizeof summary, "largest difference %d/255, %.4f%% of pixels over %d/255 (allowed %.4f%%)",
                  comparison.largestDifference, 100.0 * comparison.failingFraction, c.tolerance.maxChannelDifference,
                  100.0 * c.tolerance.maxFailingFraction);
    reportRows().push_back({c.name, actualPath, goldenPath, comparison.sameSize ? diffPath : std::string(), summary,
                            comparison.passed(c.tolerance)});
    std::printf("%s on %s: largest difference %d/255, %.4f%% of pixels over %d/255 (allowed %.4f%%)%s%s\n",
                c.name.c_str(), result.backend.c_str(), comparison.largestDifference,
                100.0 * comparison.failingFraction, c.tolerance.maxChannelDifference,
                100.0 * c.tolerance.maxFailingFraction, c.toleranceReason.empty() ? "" : "; tolerance: ",
                c.toleranceReason.c_str());
    if (!comparison.passed(c.tolerance)) {
        const std::string expectedPath = test::outputPath("snapshots/" + c.name + ".expected.png");
        writePng(expectedPath, golden.value());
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
