#pragma once
// RGBA32F pictures in and out of GL textures, for the render tests that check a pass's numbers rather than its
// 8-bit output.
#include "gl/gl.h"

#include <vector>

namespace glint::testing {

struct Texel {
    float r, g, b, a;
};

struct FloatImage {
    int width = 0, height = 0;
    std::vector<Texel> texels;  // row 0 at the bottom, as GL holds it
    Texel& at(int x, int y) { return texels[static_cast<std::size_t>(y) * width + x]; }
    const Texel& at(int x, int y) const { return texels[static_cast<std::size_t>(y) * width + x]; }
};

// Replaces level 0 of `texture` (already allocated at the image's size) with the image.
inline void upload(GLuint texture, const FloatImage& image) {
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, image.texels.data());
}

// Level 0 of `texture`, width x height texels, read through a framebuffer of its own.
inline FloatImage readBack(GLuint texture, int width, int height) {
    FloatImage image{width, height, std::vector<Texel>(static_cast<std::size_t>(width) * height)};
    GLuint framebuffer = 0;
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, image.texels.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer);
    return image;
}

}  // namespace glint::testing
