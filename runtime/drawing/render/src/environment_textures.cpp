#include "environment_textures.h"

#include "gl_context.h"

namespace glint {
namespace {

void uploadLevel(GLint level, const RadianceImage& image) {
    // RGB16F from float data is filterable in OpenGL ES 3.0; the driver converts to half floats.
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGB16F, image.width(), image.height(), 0, GL_RGB, GL_FLOAT, image.data());
}

// u wraps around the sphere; v stops at the poles.
void setEquirectSampling(GLint minFilter, GLint maxLevel) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, maxLevel);
}

}  // namespace

EnvironmentTextures::EnvironmentTextures() {
    glGenTextures(1, &specular_);
    glGenTextures(1, &diffuse_);
}

EnvironmentTextures::~EnvironmentTextures() {
    if (gl::objectsAbandoned()) return;
    glDeleteTextures(1, &specular_);
    glDeleteTextures(1, &diffuse_);
}

void EnvironmentTextures::update(const EnvironmentMaps& maps) {
    if (resident_ && residentGeneration_ == maps.generation) return;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    {
        const gl::UploadBinding binding(specular_);
        for (std::size_t level = 0; level < maps.specular.size(); ++level) {
            uploadLevel(static_cast<GLint>(level), maps.specular[level]);
        }
        const GLint maxLevel = static_cast<GLint>(maps.specular.size()) - 1;
        setEquirectSampling(GL_LINEAR_MIPMAP_LINEAR, maxLevel);
        specularMaxLevel_ = static_cast<float>(maxLevel);
    }
    const gl::UploadBinding binding(diffuse_);
    uploadLevel(0, maps.diffuse);
    setEquirectSampling(GL_LINEAR, 0);

    residentGeneration_ = maps.generation;
    resident_ = true;
}

}  // namespace glint
