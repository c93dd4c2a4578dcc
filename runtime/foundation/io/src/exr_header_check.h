#pragma once
// A walk over an OpenEXR file's headers before OpenCV hands it to OpenEXR.
#include <glint/Result.h>

#include <cstdint>
#include <span>

namespace glint {

inline bool isOpenExr(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 4 && bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 && bytes[3] == 0x01;
}

// OpenEXR 3.1 allocates an attribute of unknown type, and a preview image, at the size the file declares before
// reading it, so a few hundred bytes could make it allocate and clear gigabytes (found by fuzzing). It reads the
// standard types by their own layout, not by the declared size, so a size that disagrees with the layout makes
// it read what follows as another attribute. The walk holds every attribute of every header to both: its size
// fits in the file and matches its type's layout. It also bounds the data window and the tile size, from which
// OpenEXR sizes its buffers before it reads a pixel. The pixel data is OpenEXR's to check.
Result<void> checkExrHeaders(std::span<const std::uint8_t> bytes);

}  // namespace glint
