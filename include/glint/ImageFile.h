#pragma once
// 8-bit image files: a frame from Renderer::readPixels() written as a PNG, and images read back (a test's golden).
#include <glint/Export.h>
#include <glint/Image.h>
#include <glint/Result.h>

#include <string>

namespace glint {

// Writes `image` as a PNG at the strongest compression: RGB when every pixel is opaque (a rendered frame, in
// about two thirds of the space), RGBA otherwise. The error names the path.
GLINT_API Result<bool> writePng(const Rgba8Image& image, const std::string& path);
// Reads any 8-bit image file OpenCV knows (PNG, JPEG, ...) as RGBA; grey and RGB gain an opaque alpha. The error
// names the path.
GLINT_API Result<Rgba8Image> readImage8(const std::string& path);

}  // namespace glint
