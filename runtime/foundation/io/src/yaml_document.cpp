#include "io/yaml_document.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace glint {
namespace {

std::string shortNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace

std::string describeYamlException(const YAML::Exception& exception) {
    // yaml-cpp counts lines and columns from 0, and marks none (-1) for errors that have no place.
    if (exception.mark.is_null()) return exception.msg;
    return "line " + std::to_string(exception.mark.line + 1) + ", column " + std::to_string(exception.mark.column + 1) +
           ": " + exception.msg;
}

Result<YAML::Node> parseYamlMap(const std::string& text) {
    if (text.empty()) return Error{"the file is empty"};
    // A text file holds no NUL byte; one means the file is not text, whatever a parser would make of the rest.
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        return Error{"a NUL byte at offset " + std::to_string(nul) + ": not a text file"};
    }
    try {
        YAML::Node root = YAML::Load(text);
        if (!root.IsMap()) return Error{"not a YAML map of keys and values"};
        return root;
    } catch (const YAML::Exception& exception) {
        return Error{describeYamlException(exception)};
    }
}

bool isPresent(const YAML::Node& node) { return node.IsDefined() && !node.IsNull(); }

Result<double> readYamlNumber(const YAML::Node& node, const std::string& what, double low, double high) {
    double value = 0.0;
    if (!isPresent(node) || !node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
        return Error{what + " is missing or not a number"};
    }
    if (!(value >= low && value <= high)) {
        return Error{what + " is " + shortNumber(value) + ", outside " + shortNumber(low) + ".." + shortNumber(high)};
    }
    return value;
}

Result<int> readYamlInteger(const YAML::Node& node, const std::string& what, int low, int high) {
    Result<double> value = readYamlNumber(node, what, low, high);
    if (!value) return value.failure();
    if (value.value() != std::floor(value.value())) return Error{what + " is " + shortNumber(value.value()) + ", not a whole number"};
    return static_cast<int>(value.value());
}

Result<std::string> readYamlString(const YAML::Node& node, const std::string& what) {
    if (!isPresent(node) || !node.IsScalar()) return Error{what + " is missing or not text"};
    return node.Scalar();
}

Result<std::vector<double>> readYamlNumbers(const YAML::Node& node, const std::string& what) {
    if (!isPresent(node) || !node.IsSequence()) return Error{what + " is missing or not a list"};
    std::vector<double> values;
    values.reserve(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) {
        Result<double> value = readYamlNumber(node[i], what + "[" + std::to_string(i) + "]",
                                              -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
        if (!value) return value.failure();
        values.push_back(value.value());
    }
    return values;
}

Result<YamlMatrix> readYamlMatrix(const YAML::Node& node, const std::string& what) {
    if (!isPresent(node) || !node.IsMap()) return Error{what + " is missing or not a matrix"};
    YamlMatrix matrix;
    Result<int> rows = readYamlInteger(node["rows"], what + ": rows", 1, 1 << 20);
    if (!rows) return rows.failure();
    Result<int> cols = readYamlInteger(node["cols"], what + ": cols", 1, 1 << 20);
    if (!cols) return cols.failure();
    Result<std::string> type = readYamlString(node["dt"], what + ": dt");
    if (!type) return type.failure();
    if (type.value() != "f" && type.value() != "d") {
        return Error{what + ": dt is '" + type.value() + "', expected f or d (one channel of floats)"};
    }
    Result<std::vector<double>> values = readYamlNumbers(node["data"], what + ": data");
    if (!values) return values.failure();
    const std::size_t expected = static_cast<std::size_t>(rows.value()) * static_cast<std::size_t>(cols.value());
    if (values.value().size() != expected) {
        return Error{what + " declares " + std::to_string(rows.value()) + "x" + std::to_string(cols.value()) + " but holds " +
                     std::to_string(values.value().size()) + " values"};
    }
    return YamlMatrix{rows.value(), cols.value(), std::move(values.value())};
}

}  // namespace glint
