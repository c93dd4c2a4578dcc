#pragma once
// 8-bit sRGB PNG files: what `glint snap` writes and what snapshot tests compare.
#include <glint/Image.h>
#include <glint/Result.h>

#include <cstdint>
#include <span>
#include <string>

namespace glint {

Result<bool> writePng(const std::string& path, const Rgba8Image& image);
// Reads any 8-bit image file OpenCV knows (PNG, JPEG, ...) as RGBA; grey and RGB gain an opaque alpha.
Result<Rgba8Image> readImage8(const std::string& path);
// The same from the file's bytes, which is how readImage8 decodes them; `name` stands for the file in errors.
Result<Rgba8Image> decodeImage8(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace glint
