#pragma once
// Where the device orientation R (device -> world, CONVENTIONS.md) comes from between environment captures, named
// by a source string (docs/lighting.md, "Orientation sources"):
//   fixed:YAW,PITCH,ROLL   a constant orientation, degrees, R = Ry(yaw) Rx(pitch) Rz(roll)
//   script:FILE            timed rotations from a text file, slerped between keys (orientation_script.h)
//   iio[:DEVICE_DIR]       a Linux IIO accelerometer + gyroscope fused by a complementary filter (iio_orientation.h)
// The renderer rotates lookup vectors by it: d_map = R0 * R^-1 * d (seed eq. 4.3 with quaternions).
#include <glint/Orientation.h>
#include <glint/Result.h>

#include <memory>
#include <string>

namespace glint {

class OrientationSource {
public:
    virtual ~OrientationSource() = default;
    // The orientation at `seconds` since the source was opened (the caller's clock: frame time in the viewer,
    // --time in snap). Sensor sources read the sensor now and integrate from the previous call.
    virtual Result<Orientation> sample(double seconds) = 0;
    // The source string it was opened from and what it is, for messages.
    virtual std::string describe() const = 0;
};

struct OrientationSourceOptions {
    std::string iioRoot = "/sys/bus/iio/devices";  // where `iio` looks for iio:device* directories
};

Result<std::unique_ptr<OrientationSource>> openOrientationSource(const std::string& spec,
                                                                 const OrientationSourceOptions& options = {});

// The inverse of Orientation::fromYawPitchRoll (R = Ry(yaw) Rx(pitch) Rz(roll)); at pitch +-90 degrees, where yaw and
// roll turn about the same axis, roll is 0.
YawPitchRollDegrees yawPitchRollFromOrientation(const Orientation& orientation);

// "YAW,PITCH,ROLL" in degrees, three finite numbers.
Result<YawPitchRollDegrees> parseYawPitchRoll(const std::string& text);

}  // namespace glint
