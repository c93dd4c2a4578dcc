// One snapshot case rendered and compared with its golden, and the HTML page that shows a run's cases.
#include "snapshot/snapshot_cases.h"

#include <glint/ImageFile.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

bool identical(const Rgba8Image& a, const Rgba8Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::equal(a.data(), a.data() + static_cast<std::size_t>(a.width()) * a.height(), b.data());
}

std::string htmlEscaped(const std::string& text) {
    std::string escaped;
    for (const char ch : text) {
        switch (ch) {
        case '<': escaped += "&lt;"; break;
        case '>': escaped += "&gt;"; break;
        case '&': escaped += "&amp;"; break;
        case '"': escaped += "&quot;"; break;
        default: escaped += ch;
        }
    }
    return escaped;
}

}  // namespace

SnapshotCheck checkSnapshotCase(const SnapshotCase& snapshotCase, const std::string& outputFolder, bool update) {
    SnapshotCheck check;
    const SnapshotResult result = renderSnapshot(snapshotCase.request);
    check.diagnostics = result.diagnostics;
    check.backend = result.backend;
    if (!result.ok()) {
        check.message = result.error.empty() ? "the markup has errors" : result.error;
        return check;
    }
    std::error_code ignored;
    fs::create_directories(outputFolder, ignored);
    const fs::path folder(outputFolder);
    const auto written = [&](const Rgba8Image& image, const std::string& suffix, std::string& path) {
        path = (folder / (snapshotCase.name + suffix)).string();
        if (Result<bool> wrote = writePng(image, path); !wrote) {
            check.message = wrote.error();
            path.clear();
            return false;
        }
        return true;
    };
    if (!written(result.image, ".actual.png", check.actualPath)) return check;

    Result<Rgba8Image> golden = readImage8(snapshotCase.goldenPath);
    if (update) {
        if (golden && identical(golden.value(), result.image)) {
            check.verdict = SnapshotVerdict::unchanged;
            check.message = "identical to " + snapshotCase.goldenPath;
            return check;
        }
        fs::create_directories(fs::path(snapshotCase.goldenPath).parent_path(), ignored);
        if (Result<bool> wrote = writePng(result.image, snapshotCase.goldenPath); !wrote) {
            check.message = wrote.error();
            return check;
        }
        check.verdict = SnapshotVerdict::updated;
        check.message = (golden ? "changed " : "created ") + snapshotCase.goldenPath;
        return check;
    }
    if (!golden) {
        const bool missing = !fs::exists(snapshotCase.goldenPath, ignored);
        check.verdict = missing ? SnapshotVerdict::missingGolden : SnapshotVerdict::failed;
        check.message = missing ? "no golden " + snapshotCase.goldenPath + "; run with --update to make it"
                                : golden.error();
        return check;
    }
    check.comparison = compareImages(result.image, golden.value(), snapshotCase.tolerance);
    check.message = check.comparison.summary(snapshotCase.tolerance);
    if (check.comparison.passed(snapshotCase.tolerance)) {
        check.verdict = SnapshotVerdict::passed;
        return check;
    }
    check.verdict = SnapshotVerdict::failed;
    written(golden.value(), ".expected.png", check.expectedPath);
    if (check.comparison.sameSize) written(check.comparison.diff, ".diff.png", check.diffPath);
    return check;
}

Result<std::string> writeSnapshotReport(const std::string& outputFolder, const std::vector<SnapshotCase>& cases,
                                        const std::vector<SnapshotCheck>& checks) {
    const std::string path = (fs::path(outputFolder) / "index.html").string();
    std::error_code ignored;
    fs::create_directories(outputFolder, ignored);
    std::ofstream html(path);
    if (!html) return Error("cannot write the report").in(path);
    html << "<!doctype html><meta charset=\"utf-8\"><title>Snapshot tests</title>\n"
            "<style>body{font:14px sans-serif;background:#222;color:#ddd}img{max-width:32vw;margin:2px}"
            ".fail{color:#f66}.pass{color:#6d6}td{vertical-align:top}</style>\n"
            "<h1>Snapshot tests</h1><p>A passing case shows its frame; a failing one actual | expected (golden) | "
            "difference (x8, failing pixels magenta).</p>\n<table>\n";
    for (std::size_t i = 0; i < cases.size() && i < checks.size(); ++i) {
        const SnapshotCheck& check = checks[i];
        html << "<tr><td colspan=3><h3 class=\"" << (check.ok() ? "pass" : "fail") << "\">"
             << htmlEscaped(cases[i].name) << " — " << (check.ok() ? "pass" : "FAIL") << "</h3>"
             << htmlEscaped(check.message) << "</td></tr>\n";
        // A passing case shows its frame alone, so the page still shows the whole suite at a glance.
        const std::vector<std::string> images =
            check.ok() ? std::vector<std::string>{check.actualPath}
                       : std::vector<std::string>{check.actualPath, check.expectedPath, check.diffPath};
        html << "<tr>";
        for (const std::string& image : images) {
            // Beside the page, so the folder can be moved or published as it is.
            html << "<td>"
                 << (image.empty() ? "(none)"
                                   : "<img src=\"" + htmlEscaped(fs::path(image).filename().string()) + "\">")
                 << "</td>";
        }
        html << "</tr>\n";
    }
    html << "</table>\n";
    if (!html) return Error("cannot write the report").in(path);
    return path;
}

}  // namespace glint
