#include "mesh_cache.h"

#include "io/obj_mesh.h"
#include "gl_context.h"

#include <glm/geometric.hpp>

#include <cstddef>

namespace glint {

MeshCache::~MeshCache() { clear(); }

void MeshCache::clear() {
    if (!gl::objectsAbandoned()) {
        for (auto& [path, entry] : entries_) {
            if (!entry) continue;
            glDeleteVertexArrays(1, &entry.value().vertexArray);
            glDeleteBuffers(1, &entry.value().vertexBuffer);
            glDeleteBuffers(1, &entry.value().indexBuffer);
        }
    }
    entries_.clear();
}

Result<GpuMesh> MeshCache::mesh(const std::string& path) {
    if (const auto found = entries_.find(path); found != entries_.end()) return found->second;
    Result<Mesh> loaded = loadObj(path);
    if (!loaded) return entries_.emplace(path, Error{loaded.error()}).first->second;
    const Mesh& m = loaded.value();
    GpuMesh gpu;
    gpu.centre = 0.5f * (m.boundsMin + m.boundsMax);
    gpu.radius = std::max(0.5f * glm::length(m.boundsMax - m.boundsMin), 1e-6f);
    gpu.indexCount = static_cast<GLsizei>(m.indices.size());
    glGenVertexArrays(1, &gpu.vertexArray);
    glGenBuffers(1, &gpu.vertexBuffer);
    glGenBuffers(1, &gpu.indexBuffer);
    glBindVertexArray(gpu.vertexArray);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertexBuffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(MeshVertex)), m.vertices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indexBuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    return entries_.emplace(path, gpu).first->second;
}

}  // namespace glint
