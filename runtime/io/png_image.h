#pragma once
// 8-bit sRGB PNG files: what `glint snap` writes and what snapshot tests compare.
#include <glint/Image.h>
#include <glint/Result.h>

#include <string>

namespace glint {

Result<bool> writePng(const std::string& path, const Rgba8Image& image);
Result<Rgba8Image> readPng(const std::string& path);

}  // namespace glint
