#pragma once
// The GL copy of the shared lighting maps: one upload per new map set, read by every widget.
#include <glint/EnvironmentMaps.h>

#include "gl/gl.h"

#include <cstdint>

namespace glint {

class EnvironmentTextures {
public:
    EnvironmentTextures();
    ~EnvironmentTextures();
    EnvironmentTextures(const EnvironmentTextures&) = delete;
    EnvironmentTextures& operator=(const EnvironmentTextures&) = delete;

    // Uploads `maps` unless this generation is already resident.
    void update(const EnvironmentMaps& maps);

    GLuint specular() const { return specular_; }
    GLuint diffuse() const { return diffuse_; }
    float specularMaxLevel() const { return specularMaxLevel_; }

private:
    GLuint specular_ = 0;
    GLuint diffuse_ = 0;
    float specularMaxLevel_ = 0.0f;
    std::uint64_t residentGeneration_ = 0;
    bool resident_ = false;
};

}  // namespace glint
