#pragma once
// Fuses a gyroscope and an accelerometer into the device orientation R (device -> world, CONVENTIONS.md).
//
// Each update takes the body rates w (device frame, rad/s), the specific force a (device frame, m/s^2: what an
// accelerometer reads, pointing up, away from gravity, when the device is at rest) and the time step dt:
//
//  1. Gyro integration. For rates constant over the step, R' = R * exp(w dt / 2) as quaternions, that is
//     R' = R * q(axis = w / |w|, angle = |w| dt): the body-frame rotation is applied on the right.
//  2. Tilt correction. The measured up direction in the world frame is u = R' * a / |a|; at the true orientation it
//     is world up (0, 1, 0) (+y up along the screen when the device is upright). The rotation E that takes u onto
//     (0, 1, 0) has its axis u x (0, 1, 0), which is horizontal, so it corrects pitch and roll and never touches
//     yaw: yaw comes from the gyro alone (there is no magnetometer). The filter applies the fraction 1 - alpha of
//     E: R'' = slerp(I, E, 1 - alpha) * R', with alpha = tau / (tau + dt), the complementary filter's gyro weight
//     for the time constant tau. Tilt errors decay as alpha^n: by a factor e about every tau seconds.
//     Accelerations far from 1 g (|a| outside [0.5 g, 1.5 g], a shaken or falling device, or no reading) skip the
//     correction for that step.
#include <glint/Orientation.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace glint {

struct ComplementaryFilterSettings {
    double tiltTimeConstantSeconds = 0.5;  // tau above
    double gravity = 9.80665;              // m/s^2, for the plausibility window of the accelerometer
};

class ComplementaryFilter {
public:
    explicit ComplementaryFilter(ComplementaryFilterSettings settings = {},
                                 glm::dquat initial = glm::dquat(1.0, 0.0, 0.0, 0.0))
        : settings_(settings), deviceToWorld_(glm::normalize(initial)) {}

    // One step as described above; returns the new orientation.
    glm::dquat update(glm::dvec3 gyroRadiansPerSecond, glm::dvec3 specificForce, double dtSeconds);

    // The same step as a pure function of the state.
    static glm::dquat step(const ComplementaryFilterSettings& settings, glm::dquat deviceToWorld,
                           glm::dvec3 gyroRadiansPerSecond, glm::dvec3 specificForce, double dtSeconds);

    // The orientation that the specific force alone implies, with no yaw: the shortest rotation taking the
    // device-frame up direction a / |a| onto world up (used to start a filter from a first reading).
    static glm::dquat tiltFromGravity(glm::dvec3 specificForce);

    glm::dquat deviceToWorld() const { return deviceToWorld_; }
    Orientation orientation() const { return Orientation(glm::quat(deviceToWorld_)); }
    void reset(glm::dquat deviceToWorld) { deviceToWorld_ = glm::normalize(deviceToWorld); }

private:
    ComplementaryFilterSettings settings_;
    glm::dquat deviceToWorld_;
};

}  // namespace glint
