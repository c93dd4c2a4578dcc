#pragma once
// The one place that includes the GL API headers: OpenGL ES 3.0, the dialect of every backend.
#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>

namespace glint::gl {

// The texture unit that uploads and allocations bind on; no draw samples from it (the renderer's draws use units
// 0-7). Binding a texture to change it on whatever unit is active would replace, mid-frame, what a draw bound there.
inline constexpr GLenum kUploadUnit = GL_TEXTURE15;

// Binds `texture` (2D) on the upload unit for the scope, then makes the unit active before it active again.
class UploadBinding {
public:
    explicit UploadBinding(GLuint texture) {
        glGetIntegerv(GL_ACTIVE_TEXTURE, &previousUnit_);
        glActiveTexture(kUploadUnit);
        glBindTexture(GL_TEXTURE_2D, texture);
    }
    ~UploadBinding() { glActiveTexture(static_cast<GLenum>(previousUnit_)); }
    UploadBinding(const UploadBinding&) = delete;
    UploadBinding& operator=(const UploadBinding&) = delete;

private:
    GLint previousUnit_ = GL_TEXTURE0;
};

// Filtering of the bound 2D texture for one that is read only inside its edges (offscreen targets, images, the
// glyph atlas, overlays).
inline void setClampedSampling(GLint minFilter, GLint magFilter) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace glint::gl
