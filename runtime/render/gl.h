#pragma once
// The one place that includes the GL API headers: OpenGL ES 3.0, the dialect of every backend.
#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>

namespace glint::gl {

// Filtering of the bound 2D texture for one that is read only inside its edges (offscreen targets, images, the
// glyph atlas, overlays).
inline void setClampedSampling(GLint minFilter, GLint magFilter) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace glint::gl
