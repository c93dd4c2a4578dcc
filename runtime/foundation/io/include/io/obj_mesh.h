#pragma once
// Wavefront OBJ meshes for <model src="...">: positions, normals (smooth normals are computed when the file has
// none) and triangles. Errors name the file and line.
#include <glint/Result.h>

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct MeshVertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

struct Mesh {
    std::vector<MeshVertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};
};

// Parses OBJ text: `v`, `vn`, `vt` (ignored), `f` with any number of corners (fan-triangulated), the forms
// v, v/t, v//n and v/t/n, and negative (relative) indices. Other statements are ignored.
Result<Mesh> parseObj(std::string_view text, const std::string& fileName);
Result<Mesh> loadObj(const std::string& path);

}  // namespace glint
