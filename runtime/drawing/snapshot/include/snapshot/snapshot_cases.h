#pragma once
// Snapshot tests: a cases file (docs/testing.md gives its format; tests/snapshots/cases.txt is Glint's own), each
// case rendered and compared with its golden PNG. `glint test` and Glint's own snapshot suite both run through it.
#include <glint/Diagnostic.h>
#include <glint/ImageComparison.h>
#include <glint/Result.h>

#include "snapshot/snapshot.h"

#include <string>
#include <vector>

namespace glint {

struct SnapshotCase {
    std::string name;
    int line = 0;                 // in the cases file
    SnapshotRequest request;      // its UI file and environment resolved against the cases file's folder
    ImageTolerance tolerance;
    std::string toleranceReason;  // why the case states its own tolerance, or empty
    std::string goldenPath;       // goldens/NAME.png beside the cases file
};

// Every case of a cases file, in order, or the first bad line as "FILE:LINE:COLUMN: what is wrong".
Result<std::vector<SnapshotCase>> readSnapshotCases(const std::string& casesPath);

enum class SnapshotVerdict {
    passed,         // within the case's tolerance of its golden
    failed,         // outside it, or a different size
    missingGolden,  // no golden to compare with
    notRendered,    // the UI or its environment could not be drawn
    updated,        // --update wrote a golden that was missing or differed
    unchanged,      // --update found the golden identical to the frame, to the bit
};

struct SnapshotCheck {
    SnapshotVerdict verdict = SnapshotVerdict::notRendered;
    std::string message;                  // one line: the comparison's numbers, or what stopped it
    std::vector<Diagnostic> diagnostics;  // from the markup
    std::string backend;
    ImageComparison comparison;           // measured when there was a golden to compare with
    // Written into the output folder: NAME.actual.png, and when it fails NAME.expected.png and NAME.diff.png
    // (empty when not written).
    std::string actualPath, expectedPath, diffPath;
    bool ok() const { return verdict != SnapshotVerdict::failed && verdict != SnapshotVerdict::missingGolden &&
                             verdict != SnapshotVerdict::notRendered; }
};

// Renders `snapshotCase` and compares it with its golden by the case's tolerance, writing its images into
// `outputFolder`; with `update`, writes the frame as the golden instead unless they are identical.
SnapshotCheck checkSnapshotCase(const SnapshotCase& snapshotCase, const std::string& outputFolder, bool update);

// One HTML page in `outputFolder` (index.html): every case's verdict, numbers and frame, and the expected and
// difference images beside the frame of each failing one. Returns the page's path.
Result<std::string> writeSnapshotReport(const std::string& outputFolder, const std::vector<SnapshotCase>& cases,
                                        const std::vector<SnapshotCheck>& checks);

}  // namespace glint
