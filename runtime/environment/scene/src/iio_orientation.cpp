#include "iio_orientation.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <system_error>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

bool hasChannel(const fs::path& directory, const std::string& channel) {
    std::error_code status;
    for (const char* axis : {"x", "y", "z"}) {
        if (!fs::is_regular_file(directory / ("in_" + channel + "_" + axis + "_raw"), status)) return false;
    }
    return fs::is_regular_file(directory / ("in_" + channel + "_scale"), status);
}

Result<double> readNumber(const fs::path& file) {
    std::ifstream stream(file);
    if (!stream) return Error{"cannot read '" + file.string() + "'"};
    std::string text;
    stream >> text;
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (text.empty() || used != text.size() || !std::isfinite(value)) {
        return Error{"'" + file.string() + "' does not hold a number (read '" + text + "')"};
    }
    return value;
}

}  // namespace

Result<glm::dvec3> readIioVector(const fs::path& deviceDirectory, const std::string& channel) {
    Result<double> scale = readNumber(deviceDirectory / ("in_" + channel + "_scale"));
    if (!scale) return scale.failure();
    glm::dvec3 vector(0.0);
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        Result<double> raw = readNumber(deviceDirectory / ("in_" + channel + "_" + axes[i] + "_raw"));
        if (!raw) return raw.failure();
        vector[i] = raw.value() * scale.value();
    }
    return vector;
}

Result<IioDevices> iioDevicesAt(const fs::path& deviceDirectory) {
    std::error_code status;
    if (!fs::is_directory(deviceDirectory, status)) {
        return Error{"IIO device '" + deviceDirectory.string() + "' is not a directory"};
    }
    if (!hasChannel(deviceDirectory, "accel")) {
        return Error{"IIO device '" + deviceDirectory.string() +
                     "' has no accelerometer (in_accel_{x,y,z}_raw and in_accel_scale)"};
    }
    IioDevices devices{deviceDirectory, std::nullopt};
    if (hasChannel(deviceDirectory, "anglvel")) devices.gyroscope = deviceDirectory;
    return devices;
}

Result<IioDevices> findIioDevices(const fs::path& root) {
    std::error_code status;
    if (!fs::is_directory(root, status)) {
        return Error{"no IIO devices: '" + root.string() + "' does not exist (no Linux IIO sensors on this machine)"};
    }
    std::vector<fs::path> candidates;
    for (fs::directory_iterator it(root, status), end; !status && it != end; it.increment(status)) {
        if (it->path().filename().string().rfind("iio:device", 0) == 0) candidates.push_back(it->path());
    }
    std::sort(candidates.begin(), candidates.end());
    std::optional<fs::path> accelerometer;
    std::optional<fs::path> gyroscope;
    for (const fs::path& candidate : candidates) {
        const bool accel = hasChannel(candidate, "accel");
        const bool gyro = hasChannel(candidate, "anglvel");
        if (accel && gyro) return IioDevices{candidate, candidate};
        if (accel && !accelerometer) accelerometer = candidate;
        if (gyro && !gyroscope) gyroscope = candidate;
    }
    if (!accelerometer) {
        return Error{"no IIO accelerometer under '" + root.string() + "' (looked at " +
                     std::to_string(candidates.size()) + " iio:device* director" +
                     (candidates.size() == 1 ? "y" : "ies") + " for in_accel_{x,y,z}_raw and in_accel_scale)"};
    }
    return IioDevices{*accelerometer, gyroscope};
}

IioOrientation::IioOrientation(std::string spec, IioDevices devices, ComplementaryFilterSettings settings)
    : spec_(std::move(spec)), devices_(std::move(devices)), filter_(settings) {}

Result<Orientation> IioOrientation::sample(double seconds) {
    Result<glm::dvec3> accel = readIioVector(devices_.accelerometer, "accel");
    if (!accel) return accel.failure().in(spec_);
    glm::dvec3 gyro(0.0);
    if (devices_.gyroscope) {
        Result<glm::dvec3> rates = readIioVector(*devices_.gyroscope, "anglvel");
        if (!rates) return rates.failure().in(spec_);
        gyro = rates.value();
    }
    if (!lastSeconds_) {
        filter_.reset(ComplementaryFilter::tiltFromGravity(accel.value()));
    } else {
        // The rates read now stand for the whole interval since the previous sample (rectangle rule).
        const double dt = std::clamp(seconds - *lastSeconds_, 0.0, kMaxStepSeconds);
        filter_.update(gyro, accel.value(), dt);
    }
    lastSeconds_ = seconds;
    return filter_.orientation();
}

std::string IioOrientation::describe() const {
    std::string text = spec_ + " (accelerometer " + devices_.accelerometer.string();
    text += devices_.gyroscope ? ", gyroscope " + devices_.gyroscope->string() + ")" : ", no gyroscope)";
    return text;
}

}  // namespace glint
