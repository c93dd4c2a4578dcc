#pragma once
// Device orientation: the rotation R from the device frame to the world frame (CONVENTIONS.md).
#include <glint/Export.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

namespace glint {

struct YawPitchRollDegrees {
    float yaw = 0.0f;
    float pitch = 0.0f;
    float roll = 0.0f;
};

class GLINT_API Orientation {
public:
    Orientation() = default;
    explicit Orientation(glm::quat deviceToWorld) : deviceToWorld_(glm::normalize(deviceToWorld)) {}

    // R = Ry(yaw) * Rx(pitch) * Rz(roll), angles in degrees, right-handed rotations about the world axes.
    static Orientation fromYawPitchRoll(YawPitchRollDegrees angles);

    glm::quat deviceToWorld() const { return deviceToWorld_; }

    // The rotation that takes a lookup direction in the device frame into the frame of an environment map
    // captured at orientation `capturedAt`: d_map = R0 * R^-1 * d (CONVENTIONS.md, seed eq. 4.3 generalised).
    glm::mat3 lookupRotation(const Orientation& capturedAt) const;

private:
    glm::quat deviceToWorld_{1.0f, 0.0f, 0.0f, 0.0f};
};

}  // namespace glint
