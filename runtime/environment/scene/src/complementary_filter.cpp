#include "complementary_filter.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

constexpr glm::dvec3 kWorldUp(0.0, 1.0, 0.0);

// The shortest rotation taking unit vector `from` onto unit vector `to`.
glm::dquat rotationBetween(glm::dvec3 from, glm::dvec3 to) {
    const double cosine = std::clamp(glm::dot(from, to), -1.0, 1.0);
    glm::dvec3 axis = glm::cross(from, to);
    const double sine = glm::length(axis);
    if (sine < 1e-12) {
        if (cosine > 0.0) return glm::dquat(1.0, 0.0, 0.0, 0.0);
        // Opposite vectors: any axis perpendicular to `from` will do.
        axis = glm::cross(from, std::abs(from.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1));
        return glm::angleAxis(glm::pi<double>(), glm::normalize(axis));
    }
    return glm::angleAxis(std::atan2(sine, cosine), axis / sine);
}

}  // namespace

glm::dquat ComplementaryFilter::step(const ComplementaryFilterSettings& settings, glm::dquat deviceToWorld,
                                     glm::dvec3 gyroRadiansPerSecond, glm::dvec3 specificForce, double dtSeconds) {
    const double dt = std::max(0.0, dtSeconds);
    glm::dquat q = deviceToWorld;
    // 1. q' = q * exp(w dt / 2): the body rates rotate about device axes, so the increment multiplies on the right.
    const double rate = glm::length(gyroRadiansPerSecond);
    if (rate * dt > 0.0) q = q * glm::angleAxis(rate * dt, gyroRadiansPerSecond / rate);
    q = glm::normalize(q);

    // 2. Tilt correction toward the measured up direction, about a horizontal axis only.
    const double magnitude = glm::length(specificForce);
    if (dt > 0.0 && magnitude > 0.5 * settings.gravity && magnitude < 1.5 * settings.gravity) {
        const glm::dvec3 measuredUpInWorld = q * (specificForce / magnitude);
        const glm::dquat error = rotationBetween(measuredUpInWorld, kWorldUp);
        const double tau = std::max(0.0, settings.tiltTimeConstantSeconds);
        const double alpha = tau / (tau + dt);
        q = glm::normalize(glm::slerp(glm::dquat(1.0, 0.0, 0.0, 0.0), error, 1.0 - alpha) * q);
    }
    return q;
}

glm::dquat ComplementaryFilter::tiltFromGravity(glm::dvec3 specificForce) {
    const double magnitude = glm::length(specificForce);
    if (magnitude <= 0.0) return glm::dquat(1.0, 0.0, 0.0, 0.0);
    // R maps the device-frame up (a / |a|) onto world up.
    return rotationBetween(specificForce / magnitude, kWorldUp);
}

glm::dquat ComplementaryFilter::update(glm::dvec3 gyroRadiansPerSecond, glm::dvec3 specificForce, double dtSeconds) {
    deviceToWorld_ = step(settings_, deviceToWorld_, gyroRadiansPerSecond, specificForce, dtSeconds);
    return deviceToWorld_;
}

}  // namespace glint
