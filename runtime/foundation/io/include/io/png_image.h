#pragma once
// 8-bit images from files and bytes: the public writePng and readImage8 (glint/ImageFile.h), and the decoder they
// and the UI's images share.
#include <glint/ImageFile.h>

#include <cstdint>
#include <span>
#include <string>

namespace glint {

// readImage8 from the file's bytes, which is how readImage8 decodes them; `name` stands for the file in errors.
Result<Rgba8Image> decodeImage8(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace glint
