#pragma once
// The built-in default environment: a procedural photo studio (sky gradient, soft light boxes, floor) in
// absolute radiance, baked through the same pipeline as any other environment.
#include <glint/Image.h>

namespace glint {

RadianceImage makeStudioEnvironment(int width, int height);

}  // namespace glint
