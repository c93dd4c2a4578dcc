#include "gl_target.h"

#include "gl_context.h"

namespace glint::gl {

void drawFullscreenInside(const std::optional<std::vector<WindowRect>>& parts) {
    if (!parts) {
        glDisable(GL_SCISSOR_TEST);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        return;
    }
    glEnable(GL_SCISSOR_TEST);
    for (const WindowRect& part : *parts) {
        if (part.width <= 0 || part.height <= 0) continue;
        glScissor(part.x, part.y, part.width, part.height);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisable(GL_SCISSOR_TEST);
}

ColorTarget::~ColorTarget() {
    if (objectsAbandoned()) return;
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
    glDeleteRenderbuffers(1, &depth_);
}

bool ColorTarget::ensure(PixelSize size, bool withDepth) {
    size.width = size.width < 1 ? 1 : size.width;
    size.height = size.height < 1 ? 1 : size.height;
    if (framebuffer_ != 0 && size.width == size_.width && size.height == size_.height && withDepth == hasDepth_) {
        return true;
    }
    if (texture_ == 0) glGenTextures(1, &texture_);
    if (framebuffer_ == 0) glGenFramebuffers(1, &framebuffer_);
    const UploadBinding binding(texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, size.width, size.height, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
    setClampedSampling(GL_LINEAR, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    if (withDepth) {
        if (depth_ == 0) glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.width, size.height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    }
    size_ = size;
    hasDepth_ = withDepth;
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void ColorTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, size_.width, size_.height);
}

void bindPassSource(const Program& program, const ColorTarget& source) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, source.texture());
    glUniform1i(program.uniform("uSource"), 0);
    glUniform2f(program.uniform("uSourceSize"), static_cast<float>(source.size().width),
                static_cast<float>(source.size().height));
}

}  // namespace glint::gl
