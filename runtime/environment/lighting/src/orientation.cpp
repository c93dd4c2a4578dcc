#include <glint/Orientation.h>

#include <glm/gtc/matrix_transform.hpp>

namespace glint {

Orientation Orientation::fromYawPitchRoll(YawPitchRollDegrees angles) {
    const glm::quat yaw = glm::angleAxis(glm::radians(angles.yaw), glm::vec3(0, 1, 0));
    const glm::quat pitch = glm::angleAxis(glm::radians(angles.pitch), glm::vec3(1, 0, 0));
    const glm::quat roll = glm::angleAxis(glm::radians(angles.roll), glm::vec3(0, 0, 1));
    return Orientation(yaw * pitch * roll);
}

glm::mat3 Orientation::lookupRotation(const Orientation& capturedAt) const {
    return glm::mat3_cast(capturedAt.deviceToWorld_ * glm::inverse(deviceToWorld_));
}

}  // namespace glint
