#include "scene/orientation_source.h"

#include "iio_orientation.h"
#include "orientation_script.h"

#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

class FixedOrientation final : public OrientationSource {
public:
    FixedOrientation(std::string spec, Orientation orientation) : spec_(std::move(spec)), orientation_(orientation) {}
    Result<Orientation> sample(double) override { return orientation_; }
    std::string describe() const override { return spec_; }

private:
    std::string spec_;
    Orientation orientation_;
};

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

Result<YawPitchRollDegrees> parseYawPitchRoll(const std::string& text) {
    float angles[3] = {};
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = text.find(',', start);
        if ((i == 2) != (comma == std::string::npos)) return Error{"'" + text + "' is not YAW,PITCH,ROLL in degrees"};
        const std::string field = text.substr(start, i == 2 ? std::string::npos : comma - start);
        std::size_t used = 0;
        float value = 0.0f;
        try {
            value = std::stof(field, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (field.empty() || used != field.size() || !std::isfinite(value)) {
            return Error{"'" + text + "' is not YAW,PITCH,ROLL in degrees"};
        }
        angles[i] = value;
        start = comma + 1;
    }
    return YawPitchRollDegrees{angles[0], angles[1], angles[2]};
}

YawPitchRollDegrees yawPitchRollFromOrientation(const Orientation& orientation) {
    // R = Ry(a) Rx(b) Rz(c) has row 1 = (cos b sin c, cos b cos c, -sin b), R02 = sin a cos b, R22 = cos a cos b.
    // glm matrices are column-major: m[column][row].
    const glm::mat3 m = glm::mat3_cast(orientation.deviceToWorld());
    const float sinPitch = std::clamp(-m[2][1], -1.0f, 1.0f);
    const float pitch = std::asin(sinPitch);
    float yaw = 0.0f;
    float roll = 0.0f;
    if (std::abs(sinPitch) < 0.99999f) {
        yaw = std::atan2(m[2][0], m[2][2]);
        roll = std::atan2(m[0][1], m[1][1]);
    } else {
        // Gimbal lock: R = Ry(a -+ c) Rx(+-90); put all of it into yaw. Column 0 is (cos a', 0, -sin a').
        yaw = std::atan2(-m[0][2], m[0][0]);
    }
    return {glm::degrees(yaw), glm::degrees(pitch), glm::degrees(roll)};
}

Result<std::unique_ptr<OrientationSource>> openOrientationSource(const std::string& spec,
                                                                 const OrientationSourceOptions& options) {
    if (startsWith(spec, "fixed:")) {
        Result<YawPitchRollDegrees> angles = parseYawPitchRoll(spec.substr(6));
        if (!angles) return angles.failure().in("orientation source '" + spec + "'");
        return std::unique_ptr<OrientationSource>(
            std::make_unique<FixedOrientation>(spec, Orientation::fromYawPitchRoll(angles.value())));
    }
    if (startsWith(spec, "script:")) {
        Result<OrientationScript> script = OrientationScript::load(spec.substr(7));
        if (!script) return script.failure();
        return std::unique_ptr<OrientationSource>(std::make_unique<OrientationScript>(std::move(script.value())));
    }
    if (spec == "iio" || startsWith(spec, "iio:")) {
        Result<IioDevices> devices = spec == "iio" ? findIioDevices(options.iioRoot) : iioDevicesAt(spec.substr(4));
        if (!devices) return devices.failure().in("orientation source '" + spec + "'");
        return std::unique_ptr<OrientationSource>(std::make_unique<IioOrientation>(spec, std::move(devices.value())));
    }
    return Error{"unknown orientation source '" + spec +
                 "' (use fixed:YAW,PITCH,ROLL, script:FILE or iio[:DEVICE_DIR])"};
}

}  // namespace glint
