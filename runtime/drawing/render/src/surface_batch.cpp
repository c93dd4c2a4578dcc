#include "surface_batch.h"

#include "gl_context.h"

#include <glm/trigonometric.hpp>

#include <iterator>

namespace glint {
namespace {

// surface.vert.glsl's bevel profiles.
float bevelIndex(BevelProfile profile) {
    switch (profile) {
        case BevelProfile::Flat: return 0.0f;
        case BevelProfile::Round: return 1.0f;
        case BevelProfile::Chamfer: return 2.0f;
    }
    return 0.0f;
}

}  // namespace

SurfaceBatch::SurfaceBatch() {
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &instanceBuffer_);
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
    for (GLuint attribute = 0; attribute < 6; ++attribute) {
        glEnableVertexAttribArray(attribute);
        glVertexAttribPointer(attribute, 4, GL_FLOAT, GL_FALSE, kFloatsPerSurface * sizeof(float),
                              reinterpret_cast<void*>(attribute * 4 * sizeof(float)));
        glVertexAttribDivisor(attribute, 1);
    }
    glBindVertexArray(0);
}

SurfaceBatch::~SurfaceBatch() {
    if (gl::objectsAbandoned()) return;
    glDeleteVertexArrays(1, &vertexArray_);
    glDeleteBuffers(1, &instanceBuffer_);
}

void SurfaceBatch::append(const LitSurface& s) {
    const Material& m = s.material;
    const float instance[kFloatsPerSurface] = {
        s.rect.x, s.rect.y, s.rect.width, s.rect.height,
        s.shape.cornerRadius, bevelIndex(s.shape.bevel), s.shape.bevelWidth, s.shape.curvature,
        m.albedo.r, m.albedo.g, m.albedo.b, m.roughness,
        m.specularColor.r, m.specularColor.g, m.specularColor.b, s.opacity,
        m.attDiffuse, m.attReflection, m.anisotropy, glm::radians(m.brushAngleDegrees),
        s.emission.r, s.emission.g, s.emission.b, 0.0f};
    instances_.insert(instances_.end(), std::begin(instance), std::end(instance));
}

void SurfaceBatch::draw() {
    if (instances_.empty()) return;
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances_.size() * sizeof(float)), instances_.data(),
                 GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(instances_.size() / kFloatsPerSurface));
    instances_.clear();
}

}  // namespace glint
