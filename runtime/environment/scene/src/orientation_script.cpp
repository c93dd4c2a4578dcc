#include "orientation_script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace glint {
namespace {

Error lineError(const std::string& name, int line, const std::string& message) {
    return Error{message}.in(name + ":" + std::to_string(line));
}

}  // namespace

Result<OrientationScript> OrientationScript::load(const std::string& path) {
    std::ifstream file(path);
    if (!file) return Error{"orientation script '" + path + "': cannot open the file"};
    std::ostringstream text;
    text << file.rdbuf();
    return parse(text.str(), path);
}

Result<OrientationScript> OrientationScript::parse(const std::string& text, const std::string& name) {
    OrientationScript script;
    script.name_ = name;
    std::istringstream lines(text);
    std::string line;
    int lineNumber = 0;
    while (std::getline(lines, line)) {
        ++lineNumber;
        if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        std::string first;
        if (!(fields >> first)) continue;  // blank or comment only
        fields.clear();
        fields.seekg(0);
        double values[4] = {};
        for (int i = 0; i < 4; ++i) {
            std::string field;
            if (!(fields >> field)) {
                return lineError(name, lineNumber,
                                 "expected TIME_SECONDS YAW PITCH ROLL, found " + std::to_string(i) + " number" +
                                     (i == 1 ? "" : "s"));
            }
            std::size_t used = 0;
            double value = 0.0;
            try {
                value = std::stod(field, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != field.size() || !std::isfinite(value)) {
                return lineError(name, lineNumber, "'" + field + "' is not a number");
            }
            values[i] = value;
        }
        if (std::string extra; fields >> extra) {
            return lineError(name, lineNumber, "unexpected '" + extra + "' after TIME_SECONDS YAW PITCH ROLL");
        }
        if (!script.keys_.empty() && values[0] <= script.keys_.back().timeSeconds) {
            return lineError(name, lineNumber,
                             "time " + std::to_string(values[0]) + " does not increase (previous key at " +
                                 std::to_string(script.keys_.back().timeSeconds) + ")");
        }
        const Orientation key = Orientation::fromYawPitchRoll(
            {static_cast<float>(values[1]), static_cast<float>(values[2]), static_cast<float>(values[3])});
        script.keys_.push_back({values[0], key.deviceToWorld()});
    }
    if (script.keys_.empty()) return lineError(name, std::max(lineNumber, 1), "no orientation keys");
    return script;
}

Result<Orientation> OrientationScript::sample(double seconds) {
    if (seconds <= keys_.front().timeSeconds) return Orientation(keys_.front().deviceToWorld);
    if (seconds >= keys_.back().timeSeconds) return Orientation(keys_.back().deviceToWorld);
    const auto after = std::upper_bound(keys_.begin(), keys_.end(), seconds,
                                        [](double t, const OrientationKey& key) { return t < key.timeSeconds; });
    const OrientationKey& b = *after;
    const OrientationKey& a = *(after - 1);
    const float fraction = static_cast<float>((seconds - a.timeSeconds) / (b.timeSeconds - a.timeSeconds));
    // glm::slerp takes the shorter arc (it flips b when the quaternions' dot product is negative).
    return Orientation(glm::slerp(a.deviceToWorld, b.deviceToWorld, fraction));
}

std::string OrientationScript::describe() const {
    return "script:" + name_ + " (" + std::to_string(keys_.size()) + " keys, " +
           std::to_string(keys_.front().timeSeconds) + ".." + std::to_string(keys_.back().timeSeconds) + " s)";
}

}  // namespace glint
