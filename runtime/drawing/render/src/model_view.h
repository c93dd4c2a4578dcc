#pragma once
// How a <model> fills its widget's rectangle: the mesh scaled into the unit sphere around its centre, turned by
// the widget's pitch and yaw, and seen by a perspective camera on +z that frames the sphere, with 5% to spare,
// in the rectangle's narrower direction. Pure: no GL.
#include <glm/glm.hpp>

namespace glint {

struct ModelView {
    glm::mat4 objectToWorld{1.0f};
    glm::mat3 normalToWorld{1.0f};
    glm::mat4 worldToClip{1.0f};
    glm::vec3 cameraPosition{0.0f};
};

// `centre` and `radius`: the mesh's bounding sphere; `aspect`: the rectangle's width over its height.
ModelView modelView(glm::vec3 centre, float radius, float aspect, float yawDegrees, float pitchDegrees);

}  // namespace glint
