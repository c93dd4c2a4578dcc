#pragma once
// Textures of image widgets and material detail maps, loaded once per path and encoding. A file that cannot be
// read is reported once and drawn as nothing, so a missing picture never stops the frame.
#include <glint/RenderBackend.h>
#include <glint/Result.h>

#include "gl/gl.h"

#include <map>
#include <string>
#include <utility>

namespace glint {

// What a file's 8-bit values are. Pictures hold sRGB-encoded colour: their textures are SRGB8_ALPHA8, so the
// sampler decodes before it filters and blending between texels and mip levels happens in linear light. Detail
// maps (bump heights, normals, gloss) hold numbers, read as they are.
enum class ImageEncoding { Srgb, Linear };

class ImageCache {
public:
    ImageCache() = default;
    ~ImageCache();
    ImageCache(const ImageCache&) = delete;
    ImageCache& operator=(const ImageCache&) = delete;

    // The texture for `path` read as `encoding`, or an error (the same one every time for the same path).
    Result<GLuint> texture(const std::string& path, ImageEncoding encoding);
    // The size of the image at `path` as loaded with `encoding`, loading it when needed.
    Result<PixelSize> size(const std::string& path, ImageEncoding encoding);
    // Deletes every texture and forgets every error, so that each path is read from disk again when next asked.
    void clear();

private:
    struct Entry {
        GLuint texture = 0;
        PixelSize size;
    };
    std::map<std::pair<std::string, ImageEncoding>, Result<Entry>> entries_;
    Result<Entry> load(const std::string& path, ImageEncoding encoding);
};

}  // namespace glint
