#pragma once
// The built-in procedural environments, in absolute radiance, baked through the same pipeline as any other:
//   default     a photo studio (ceiling gradient, walls, floor, four soft light boxes)
//   area-light  the studio's key light alone in the dark: the single conventional area light that the seed's
//               figure 5.6 compares image-based lighting with
#include <glint/Image.h>

#include <optional>
#include <string_view>

namespace glint {

RadianceImage makeStudioEnvironment(int width, int height);
RadianceImage makeAreaLightEnvironment(int width, int height);

// The environment a built-in name stands for, or nothing for any other source string.
std::optional<RadianceImage> makeBuiltInEnvironment(std::string_view name, int width, int height);

}  // namespace glint
