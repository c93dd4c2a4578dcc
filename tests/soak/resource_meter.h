#pragma once
// What a long run must keep flat: the process's resident memory and the GL objects alive in the current context.
#include "gl/gl.h"

#include <unistd.h>

#include <cstddef>
#include <fstream>

namespace glint::test {

inline std::size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t totalPages = 0, residentPages = 0;
    statm >> totalPages >> residentPages;
    return residentPages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

struct GlObjectCount {
    GLuint nameHighWater = 0;  // the texture name a new object gets now: how far the driver has handed names out
    int live = 0;              // textures, buffers, framebuffers, renderbuffers, vertex arrays and programs alive
};

// Counts by asking glIs* of every name up to the high-water mark. Whether the driver reuses freed names or hands
// out ever higher ones, a leak raises the live count and nothing else does.
inline GlObjectCount countGlObjects() {
    GlObjectCount count;
    GLuint probe[6] = {};
    glGenTextures(1, &probe[0]);
    glGenBuffers(1, &probe[1]);
    glGenFramebuffers(1, &probe[2]);
    glGenRenderbuffers(1, &probe[3]);
    glGenVertexArrays(1, &probe[4]);
    probe[5] = glCreateProgram();
    GLuint highest = 0;
    for (GLuint name : probe) highest = name > highest ? name : highest;
    for (GLuint name = 1; name <= highest; ++name) {
        count.live += glIsTexture(name) + glIsBuffer(name) + glIsFramebuffer(name) + glIsRenderbuffer(name) +
                      glIsVertexArray(name) + glIsProgram(name);
    }
    count.live -= 1;  // the probe program: unlike the other probes, a program exists from its creation
    count.nameHighWater = probe[0];
    glDeleteTextures(1, &probe[0]);
    glDeleteBuffers(1, &probe[1]);
    glDeleteFramebuffers(1, &probe[2]);
    glDeleteRenderbuffers(1, &probe[3]);
    glDeleteVertexArrays(1, &probe[4]);
    glDeleteProgram(probe[5]);
    return count;
}

}  // namespace glint::test
