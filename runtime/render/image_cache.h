#pragma once
// Textures of image widgets, loaded once per path. A file that cannot be read is reported once and drawn as
// nothing, so a missing picture never stops the frame.
#include <glint/RenderBackend.h>
#include <glint/Result.h>

#include "render/gl.h"

#include <map>
#include <string>

namespace glint {

class ImageCache {
public:
    ImageCache() = default;
    ~ImageCache();
    ImageCache(const ImageCache&) = delete;
    ImageCache& operator=(const ImageCache&) = delete;

    // The texture for `path`, or an error (the same one every time for the same path).
    Result<GLuint> texture(const std::string& path);
    // The size of the image at `path`, loading it when needed.
    Result<PixelSize> size(const std::string& path);

private:
    struct Entry {
        GLuint texture = 0;
        PixelSize size;
    };
    std::map<std::string, Result<Entry>> entries_;
    Result<Entry> load(const std::string& path);
};

}  // namespace glint
