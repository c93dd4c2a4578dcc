#pragma once
// Orientation from a Linux IIO accelerometer and gyroscope (sysfs), fused by a complementary filter.
//
// A device directory (ROOT/iio:deviceN) serves the accelerometer when it has in_accel_{x,y,z}_raw and
// in_accel_scale (raw * scale = m/s^2) and the gyroscope when it has in_anglvel_{x,y,z}_raw and in_anglvel_scale
// (raw * scale = rad/s). The axes are taken as the device frame of CONVENTIONS.md (x right, y up, z out of the
// screen) and the accelerometer as reading the specific force (+g along y when upright), as the kernel's mount-matrix
// binding (Documentation/devicetree/bindings/iio/mount-matrix.txt) draws it; a mount matrix is not applied.
// Without a gyroscope, tilt follows the accelerometer and yaw stays 0.
#include "complementary_filter.h"
#include "scene/orientation_source.h"

#include <glm/vec3.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace glint {

struct IioDevices {
    std::filesystem::path accelerometer;
    std::optional<std::filesystem::path> gyroscope;
};

// Scans ROOT/iio:device* (in name order) and prefers one device that has both sensors; otherwise the first
// accelerometer and the first gyroscope. The error names ROOT and what is missing.
Result<IioDevices> findIioDevices(const std::filesystem::path& root);
// One named device directory: it must have the accelerometer; its gyroscope is used when present.
Result<IioDevices> iioDevicesAt(const std::filesystem::path& deviceDirectory);

// raw * scale for the three axes of `channel` ("accel" or "anglvel"); the error names the file.
Result<glm::dvec3> readIioVector(const std::filesystem::path& deviceDirectory, const std::string& channel);

class IioOrientation final : public OrientationSource {
public:
    IioOrientation(std::string spec, IioDevices devices, ComplementaryFilterSettings settings = {});

    // The first call starts the filter at the accelerometer's tilt (yaw 0); each later call integrates the gyro
    // over the time since the previous one (capped at kMaxStepSeconds so a stall does not spin the device).
    Result<Orientation> sample(double seconds) override;
    std::string describe() const override;

    static constexpr double kMaxStepSeconds = 0.25;

private:
    std::string spec_;
    IioDevices devices_;
    ComplementaryFilter filter_;
    std::optional<double> lastSeconds_;
};

}  // namespace glint
