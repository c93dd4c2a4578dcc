#pragma once
// Reading and writing environment images (equirect radiance).
#include <glint/Image.h>
#include <glint/Result.h>

#include <cstdint>
#include <span>
#include <string>

namespace glint {

// .hdr (Radiance RGBE) and .exr keep their absolute radiance; negative values (lossy EXR) clamp to zero and
// NaN or Inf is an error naming the file and the first bad pixel. .png and .jpg are sRGB-decoded to linear.
Result<RadianceImage> loadEnvironmentImage(const std::string& path);
// The same from the file's bytes, which is how loadEnvironmentImage decodes them; `name` stands for the file in
// errors. The format is recognised from the bytes, never from a name.
Result<RadianceImage> decodeEnvironmentImage(std::span<const std::uint8_t> bytes, const std::string& name);

// Writes a Radiance .hdr file.
Result<void> writeRadianceHdr(const std::string& path, RadianceView image);

}  // namespace glint
