#pragma once
// Camera profiles and frame set manifests: YAML in the dialect cv::FileStorage writes ("%YAML:1.0" on the first
// line, matrices as maps tagged !!opencv-matrix), or JSON, which YAML contains. They are read with yaml-cpp rather
// than cv::FileStorage: OpenCV 4.6's YAML parser never returns on some malformed text (found by fuzzing), and
// yaml-cpp names the line and column of what it cannot read. Reasons do not name the file; the callers do.
#include <glint/Result.h>

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace glint {

// The document's root, which must be a map.
Result<YAML::Node> parseYamlMap(const std::string& text);

// Whether the document gives `node` a value (a missing key and an explicit null are both absent).
bool isPresent(const YAML::Node& node);

// A finite number in [low, high]; `what` names it in the error.
Result<double> readYamlNumber(const YAML::Node& node, const std::string& what, double low, double high);

// A whole number in [low, high].
Result<int> readYamlInteger(const YAML::Node& node, const std::string& what, int low, int high);

// A scalar as text.
Result<std::string> readYamlString(const YAML::Node& node, const std::string& what);

// A list of finite numbers.
Result<std::vector<double>> readYamlNumbers(const YAML::Node& node, const std::string& what);

// A single-channel matrix as cv::FileStorage writes it: a map of rows, cols, dt (f or d) and the values in row
// order in data, which must hold exactly rows x cols of them.
struct YamlMatrix {
    int rows = 0;
    int cols = 0;
    std::vector<double> values;  // row-major
};
Result<YamlMatrix> readYamlMatrix(const YAML::Node& node, const std::string& what);

// A reader's yaml-cpp exception (a subscript of a scalar, say) as a reason, with its line and column.
std::string describeYamlException(const YAML::Exception& exception);

}  // namespace glint
