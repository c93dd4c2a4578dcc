#include "camera/response.h"

#include "io/yaml_document.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace glint::camera {

InverseResponse InverseResponse::srgb() {
    InverseResponse response;
    for (int code = 0; code < kCodes; ++code) {
        const double encoded = code / 255.0;
        const double linear = encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
        for (auto& table : response.tables_) table[static_cast<std::size_t>(code)] = static_cast<float>(linear);
    }
    response.name_ = "srgb";
    return response;
}

InverseResponse InverseResponse::gamma(double exponent) {
    InverseResponse response;
    for (int code = 0; code < kCodes; ++code) {
        const float linear = static_cast<float>(std::pow(code / 255.0, exponent));
        for (auto& table : response.tables_) table[static_cast<std::size_t>(code)] = linear;
    }
    char name[32];
    std::snprintf(name, sizeof name, "gamma %.3g", exponent);
    response.name_ = name;
    return response;
}

Result<InverseResponse> InverseResponse::fromTable(std::span<const float> values, std::string name) {
    if (values.size() != kCodes && values.size() != 3 * kCodes) {
        return Error{"inverse response of " + name + " has " + std::to_string(values.size()) +
                     " values, expected 256 or 768"};
    }
    InverseResponse response;
    response.name_ = std::move(name);
    for (int channel = 0; channel < 3; ++channel) {
        const std::size_t offset = values.size() == kCodes ? 0 : static_cast<std::size_t>(channel) * kCodes;
        auto& table = response.tables_[static_cast<std::size_t>(channel)];
        for (std::size_t code = 0; code < kCodes; ++code) {
            const float value = values[offset + code];
            if (!std::isfinite(value) || value < 0.0f) {
                return Error{"inverse response of " + response.name_ + ": channel " + std::to_string(channel) +
                             " code " + std::to_string(code) + " is " + std::to_string(value)};
            }
            if (code > 0 && value < table[code - 1]) {
                return Error{"inverse response of " + response.name_ + " decreases at channel " +
                             std::to_string(channel) + " code " + std::to_string(code)};
            }
            table[code] = value;
        }
        if (!(table[kCodes - 1] > 0.0f)) {
            return Error{"inverse response of " + response.name_ + " is zero at code 255"};
        }
        const float top = table[kCodes - 1];
        for (float& value : table) value /= top;
    }
    return response;
}

Result<InverseResponse> responseFromSpec(const std::string& spec) {
    if (spec.empty() || spec == "srgb") return InverseResponse::srgb();
    if (spec.rfind("gamma:", 0) == 0) {
        char* end = nullptr;
        const double exponent = std::strtod(spec.c_str() + 6, &end);
        if (end == spec.c_str() + 6 || *end != '\0' || !(exponent > 0.1 && exponent < 10.0)) {
            return Error{"response '" + spec + "': expected gamma:EXPONENT with an exponent in 0.1..10"};
        }
        return InverseResponse::gamma(exponent);
    }
    Result<ResponseProfile> profile = loadResponseProfile(spec);
    if (!profile) return profile.failure();
    return std::move(profile.value().response);
}

Result<ResponseProfile> loadResponseProfile(const std::string& path) {
    std::error_code ignored;
    if (!std::filesystem::is_regular_file(path, ignored)) {
        return Error{"cannot read camera profile '" + path + "': no such file"};
    }
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) return Error{"cannot read camera profile '" + path + "': the file could not be read"};
    return parseResponseProfile(text.str(), path);
}

Result<ResponseProfile> parseResponseProfile(const std::string& text, const std::string& name) {
    const std::string where = "camera profile '" + name + "'";
    Result<YAML::Node> root = parseYamlMap(text);
    if (!root) return Error{"cannot read " + where, root.failure()};
    try {
        const YAML::Node& storage = root.value();
        if (!isPresent(storage["inverse_response"])) return Error{where + " has no 'inverse_response' matrix"};
        Result<YamlMatrix> matrix = readYamlMatrix(storage["inverse_response"], where + ": 'inverse_response'");
        if (!matrix) return matrix.failure();
        const YamlMatrix& table = matrix.value();
        if (table.rows != kCodes || (table.cols != 3 && table.cols != 1)) {
            return Error{where + ": 'inverse_response' is " + std::to_string(table.rows) + "x" + std::to_string(table.cols) +
                         ", expected 256x3"};
        }
        // The file stores code-major rows; InverseResponse takes one channel after another.
        std::vector<float> values(table.values.size());
        for (int column = 0; column < table.cols; ++column) {
            for (int code = 0; code < kCodes; ++code) {
                values[static_cast<std::size_t>(column) * kCodes + static_cast<std::size_t>(code)] =
                    static_cast<float>(table.values[static_cast<std::size_t>(code) * static_cast<std::size_t>(table.cols) +
                                                    static_cast<std::size_t>(column)]);
            }
        }
        Result<InverseResponse> response = InverseResponse::fromTable(values, "profile '" + name + "'");
        if (!response) return response.failure();
        ResponseProfile profile{std::move(response.value()), {}, {}};
        for (auto [key, field] : {std::pair{"camera", &profile.camera}, std::pair{"method", &profile.method}}) {
            if (!isPresent(storage[key])) continue;
            Result<std::string> value = readYamlString(storage[key], where + ": '" + key + "'");
            if (!value) return value.failure();
            *field = value.value();
        }
        return profile;
    } catch (const YAML::Exception& exception) {
        return Error{"cannot read " + where, Error{describeYamlException(exception)}};
    }
}

Result<bool> saveResponseProfile(const std::string& path, const ResponseProfile& profile) {
    const std::string extension = std::filesystem::path(path).extension().string();
    if (extension != ".yml" && extension != ".yaml" && extension != ".json") {
        return Error{"cannot write camera profile '" + path + "': name it .yml or .json (profiles are YAML)"};
    }
    try {
        cv::FileStorage storage(path, cv::FileStorage::WRITE);
        if (!storage.isOpened()) return Error{"cannot write camera profile '" + path + "'"};
        storage << "glint_camera_profile" << 1;
        storage << "camera" << profile.camera;
        storage << "method" << profile.method;
        // OpenCV writes comments into JSON too, which JSON (and so the reader) does not allow.
        if (extension != ".json") {
            storage.writeComment("inverse response: code (row) -> relative linear exposure, columns R, G, B; code 255 -> 1");
        }
        cv::Mat table(kCodes, 3, CV_32F);
        for (int channel = 0; channel < 3; ++channel) {
            for (int code = 0; code < kCodes; ++code) table.at<float>(code, channel) = profile.response.linear(channel, code);
        }
        storage << "inverse_response" << table;
        storage.release();
        return true;
    } catch (const cv::Exception& exception) {
        return Error{"cannot write camera profile '" + path + "'", Error{exception.what()}};
    }
}

void linearise(ImageView<const Rgba8> frame, const InverseResponse& response, MutableRadianceView out) {
    const auto& red = response.channel(0);
    const auto& green = response.channel(1);
    const auto& blue = response.channel(2);
    for (int y = 0; y < frame.height(); ++y) {
        const Rgba8* in = frame.row(y);
        glm::vec3* row = out.row(y);
        for (int x = 0; x < frame.width(); ++x) row[x] = {red[in[x].r], green[in[x].g], blue[in[x].b]};
    }
}

}  // namespace glint::camera
