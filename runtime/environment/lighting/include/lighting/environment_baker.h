#pragma once
// Turns one equirect environment into a complete EnvironmentMaps set.
#include <glint/EnvironmentMaps.h>

namespace glint {

struct BakeSettings {
    int reflectionWidth = 256;  // the mirror level; height is width / 2
    int specularLevels = 5;     // mirror ... fully rough
    int diffuseWidth = 64;      // the diffuse map; height is width / 2
    DiffuseMethod diffuseMethod = DiffuseMethod::Convolution;
};

EnvironmentMaps bakeEnvironment(RadianceView equirect, const BakeSettings& settings, Orientation capturedAt);

}  // namespace glint
