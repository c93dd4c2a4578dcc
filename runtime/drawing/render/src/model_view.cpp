#include "model_view.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace glint {

ModelView modelView(glm::vec3 centre, float radius, float aspect, float yawDegrees, float pitchDegrees) {
    constexpr float kFieldOfView = glm::radians(30.0f);  // vertical
    constexpr float kMargin = 1.05f;
    // A rectangle taller than wide sees less across than up: the horizontal field of view frames the sphere.
    const float fitFov = aspect < 1.0f ? 2.0f * std::atan(std::tan(0.5f * kFieldOfView) * aspect) : kFieldOfView;
    const float distance = kMargin / std::sin(0.5f * fitFov);
    ModelView view;
    view.cameraPosition = {0.0f, 0.0f, distance};
    const glm::mat4 projection = glm::perspective(kFieldOfView, aspect, 0.1f, distance + 2.0f);
    view.worldToClip = projection * glm::translate(glm::mat4(1.0f), -view.cameraPosition);
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(pitchDegrees), glm::vec3(1, 0, 0)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(yawDegrees), glm::vec3(0, 1, 0));
    view.objectToWorld = turn * glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / radius)) * glm::translate(glm::mat4(1.0f), -centre);
    view.normalToWorld = glm::mat3(turn);
    return view;
}

}  // namespace glint
