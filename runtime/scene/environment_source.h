#pragma once
// Where an environment comes from, named by a source string shared by <lighting source="..."> and --env.
#include <glint/Image.h>
#include <glint/Result.h>

#include <string>

namespace glint {

// Reads the environment a source string names, as an equirect radiance image in the world frame:
// "default" is the built-in studio; anything else is the path of an equirect image file.
Result<RadianceImage> readEnvironment(const std::string& sourceSpec);

}  // namespace glint
