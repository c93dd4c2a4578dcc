#pragma once
// The lighting maps as one 8-bit picture, for inspectors (glint view's `i`, glint snap --inspector): the
// reflection map, each rougher specular level and the diffuse map side by side, each scaled to the same height
// and tone mapped alike (Reinhard, then sRGB) so that levels compare by eye; above them, when the set came from
// cameras, the exposures it was made from.
#include <glint/EnvironmentMaps.h>
#include <glint/Image.h>

#include <string>

namespace glint {

// Map thumbnails of `thumbnailHeight` pixels (equirect maps are twice as wide), camera frames twice as tall,
// 2 pixels apart on a dark backing.
Rgba8Image previewMaps(const EnvironmentMaps& maps, int thumbnailHeight = 48);
// What previewMaps shows, left to right, for a caption.
std::string previewCaption(const EnvironmentMaps& maps);

}  // namespace glint
