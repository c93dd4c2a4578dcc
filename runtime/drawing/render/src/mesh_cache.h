#pragma once
// GL buffers of <model> meshes, loaded once per path; a file that cannot be read gives the same error each time.
#include <glint/Result.h>

#include "gl/gl.h"

#include <glm/vec3.hpp>

#include <map>
#include <string>

namespace glint {

struct GpuMesh {
    GLuint vertexArray = 0;
    GLuint vertexBuffer = 0;
    GLuint indexBuffer = 0;
    GLsizei indexCount = 0;
    glm::vec3 centre{0.0f};
    float radius = 1.0f;  // of the bounding sphere around `centre`
};

class MeshCache {
public:
    MeshCache() = default;
    ~MeshCache();
    MeshCache(const MeshCache&) = delete;
    MeshCache& operator=(const MeshCache&) = delete;

    Result<GpuMesh> mesh(const std::string& path);
    // Deletes every mesh's buffers and forgets every error, so that each path is read again when next asked.
    void clear();

private:
    std::map<std::string, Result<GpuMesh>> entries_;
};

}  // namespace glint
