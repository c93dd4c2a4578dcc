// Reads a snapshot cases file: one case a line, columns separated by '|', '#' starting a comment line.
#include "snapshot/snapshot_cases.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

namespace glint {
namespace {

namespace fs = std::filesystem;

// One column of a line (or part of one), trimmed, with the 1-based column where its text starts.
struct Field {
    std::string text;
    int column = 1;
};

std::vector<Field> splitFields(const std::string& line, char separator) {
    std::vector<Field> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t bar = line.find(separator, start);
        const std::size_t end = bar == std::string::npos ? line.size() : bar;
        std::size_t first = line.find_first_not_of(" \t", start);
        if (first == std::string::npos || first > end) first = end;
        std::size_t last = end;
        while (last > first && (line[last - 1] == ' ' || line[last - 1] == '\t' || line[last - 1] == '\r')) --last;
        fields.push_back({line.substr(first, last - first), static_cast<int>(first) + 1});
        if (bar == std::string::npos) return fields;
        start = bar + 1;
    }
}

std::optional<double> parseNumber(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (*end != '\0' || errno != 0 || !std::isfinite(value)) return std::nullopt;
    return value;
}

// A relative path names a file beside the cases file, as a relative path in markup names one beside the markup.
std::string besideCases(const fs::path& folder, const std::string& path) {
    if (fs::path(path).is_absolute()) return path;
    return (folder / path).lexically_normal().string();
}

// `default` and `area-light` are built in; a file or a source string's file (virtual:, frames:, video:) is a
// path relative to the cases file.
std::string resolveEnvironment(const fs::path& folder, const std::string& spec) {
    if (spec == "default" || spec == "area-light") return spec;
    for (const std::string scheme : {"virtual:", "frames:", "video:"}) {
        if (spec.starts_with(scheme)) return scheme + besideCases(folder, spec.substr(scheme.size()));
    }
    return besideCases(folder, spec);
}

bool isGoldenName(const std::string& name) {
    if (name.empty() || name.front() == '.') return false;
    for (const char ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_') return false;
    }
    return true;
}

}  // namespace

Result<std::vector<SnapshotCase>> readSnapshotCases(const std::string& casesPath) {
    std::ifstream file(casesPath);
    if (!file) return Error("cannot read the cases file").in(casesPath);
    const fs::path folder = fs::path(casesPath).parent_path();
    std::vector<SnapshotCase> cases;
    std::map<std::string, int> lineOfName;
    std::string line;
    for (int lineNumber = 1; std::getline(file, line); ++lineNumber) {
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const std::vector<Field> fields = splitFields(line, '|');
        const auto at = [&](int column) {
            return casesPath + ":" + std::to_string(lineNumber) + ":" + std::to_string(column);
        };
        if (fields.size() != 5 && fields.size() != 9) {
            return Error(std::to_string(fields.size()) +
                         " columns; a case has 5 (NAME | UI FILE | ENVIRONMENT | ORIENTATION | ACTIONS), or 9 with "
                         "MAX-DIFF | MAX-FRACTION | MAX-MEAN | REASON")
                .in(at(1));
        }
        SnapshotCase snapshotCase;
        snapshotCase.line = lineNumber;
        snapshotCase.name = fields[0].text;
        if (!isGoldenName(snapshotCase.name)) {
            return Error("case name '" + snapshotCase.name +
                         "' is not a file name of letters, digits, '.', '-' and '_' (its golden is NAME.png)")
                .in(at(fields[0].column));
        }
        if (const auto [earlier, added] = lineOfName.emplace(snapshotCase.name, lineNumber); !added) {
            return Error("case '" + snapshotCase.name + "' is already on line " + std::to_string(earlier->second))
                .in(at(fields[0].column));
        }
        if (fields[1].text.empty()) return Error("the UI FILE column is empty").in(at(fields[1].column));
        snapshotCase.request.uiPath = besideCases(folder, fields[1].text);
        if (fields[2].text.empty()) {
            return Error("the ENVIRONMENT column is empty (default, a file or a source string)")
                .in(at(fields[2].column));
        }
        snapshotCase.request.environment = resolveEnvironment(folder, fields[2].text);

        std::vector<double> angles;
        for (const Field& angle : splitFields(fields[3].text, ',')) {
            if (const std::optional<double> value = parseNumber(angle.text)) angles.push_back(*value);
        }
        if (angles.size() != 3 || std::ranges::count(fields[3].text, ',') != 2) {
            return Error("orientation '" + fields[3].text + "' is not yaw,pitch,roll in degrees")
                .in(at(fields[3].column));
        }
        snapshotCase.request.orientation = {static_cast<float>(angles[0]), static_cast<float>(angles[1]),
                                            static_cast<float>(angles[2])};

        if (fields[4].text.empty()) return Error("the ACTIONS column is empty (- for none)").in(at(fields[4].column));
        if (fields[4].text != "-") {
            std::size_t start = 0;
            while ((start = fields[4].text.find_first_not_of(" \t", start)) != std::string::npos) {
                const std::size_t end = std::min(fields[4].text.find_first_of(" \t", start), fields[4].text.size());
                const std::string action = fields[4].text.substr(start, end - start);
                const int column = fields[4].column + static_cast<int>(start);
                if (action.starts_with("time:")) {
                    const std::optional<double> seconds = parseNumber(action.substr(5));
                    if (!seconds || *seconds < 0.0) {
                        return Error("'" + action + "' is not time:SECONDS with a number from 0").in(at(column));
                    }
                    if (snapshotCase.request.time) return Error("a second time: action").in(at(column));
                    snapshotCase.request.time = *seconds;
                } else {
                    snapshotCase.request.actions.push_back(action);
                }
                start = end;
            }
        }

        if (fields.size() == 9) {
            const std::optional<double> maxDifference = parseNumber(fields[5].text);
            if (!maxDifference || *maxDifference != std::floor(*maxDifference) || *maxDifference < 0 ||
                *maxDifference > 255) {
                return Error("MAX-DIFF '" + fields[5].text + "' is not a whole number from 0 to 255")
                    .in(at(fields[5].column));
            }
            const std::optional<double> fraction = parseNumber(fields[6].text);
            if (!fraction || *fraction < 0 || *fraction > 1) {
                return Error("MAX-FRACTION '" + fields[6].text + "' is not a fraction from 0 to 1")
                    .in(at(fields[6].column));
            }
            const std::optional<double> mean = parseNumber(fields[7].text);
            if (!mean || *mean < 0 || *mean > 255) {
                return Error("MAX-MEAN '" + fields[7].text + "' is not a number from 0 to 255")
                    .in(at(fields[7].column));
            }
            if (fields[8].text.empty()) {
                return Error("a case with its own tolerance says why in REASON").in(at(fields[8].column));
            }
            snapshotCase.tolerance = {static_cast<int>(*maxDifference), *fraction, *mean};
            snapshotCase.toleranceReason = fields[8].text;
        }
        snapshotCase.goldenPath = (folder / "goldens" / (snapshotCase.name + ".png")).lexically_normal().string();
        cases.push_back(std::move(snapshotCase));
    }
    return cases;
}

}  // namespace glint
