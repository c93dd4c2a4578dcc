#pragma once
// Textures of image widgets and material detail maps, loaded once per path and encoding and kept in a bounded
// cache: at most kMaxCachedImages files and kMaxCachedTexelBytes of texels (mip chains included) stay loaded, and
// past either bound the least recently used goes first (a list view scrolling through thousands of covers keeps
// those drawn lately; one evicted is read again when next drawn). A file that cannot be read is remembered as its
// error among the entries, so it is not read from disk every frame; it is drawn as nothing (the backplate its
// widget's material asks for stays: the placeholder) and the renderer names it once (reportOnce).
#include <glint/RenderBackend.h>
#include <glint/Result.h>

#include "gl/gl.h"

#include <cstddef>
#include <list>
#include <map>
#include <string>
#include <utility>

namespace glint {

// What a file's 8-bit values are. Pictures hold sRGB-encoded colour: their textures are SRGB8_ALPHA8, so the
// sampler decodes before it filters and blending between texels and mip levels happens in linear light. Detail
// maps (bump heights, normals, gloss) hold numbers, read as they are.
enum class ImageEncoding { Srgb, Linear };

// 256 files: a screen of covers several times over. 256 MiB: 160 covers of 512 x 512 with their mip chains.
inline constexpr std::size_t kMaxCachedImages = 256;
inline constexpr std::size_t kMaxCachedTexelBytes = std::size_t{256} << 20;

class ImageCache {
public:
    // `maxImages`, `maxTexelBytes`: the bounds (tests give smaller ones).
    explicit ImageCache(std::size_t maxImages = kMaxCachedImages, std::size_t maxTexelBytes = kMaxCachedTexelBytes)
        : maxImages_(maxImages), maxTexelBytes_(maxTexelBytes) {}
    ~ImageCache();
    ImageCache(const ImageCache&) = delete;
    ImageCache& operator=(const ImageCache&) = delete;

    // The texture for `path` read as `encoding`, or an error (the same one every time for the same path while it
    // stays cached). Marks it the most recently used.
    Result<GLuint> texture(const std::string& path, ImageEncoding encoding);
    // The size of the image at `path` as loaded with `encoding`, loading it when needed.
    Result<PixelSize> size(const std::string& path, ImageEncoding encoding);
    // Deletes every texture and forgets every error, so that each path is read from disk again when next asked.
    void clear();

    std::size_t entries() const { return entries_.size(); }  // files cached, unreadable ones included
    std::size_t texelBytes() const { return texelBytes_; }
    std::size_t filesRead() const { return filesRead_; }     // reads from disk so far, failed ones included

private:
    struct Entry {
        GLuint texture = 0;
        PixelSize size;
    };
    using Key = std::pair<std::string, ImageEncoding>;
    struct Cached {
        Result<Entry> entry;
        std::size_t bytes = 0;
        std::list<Key>::iterator recent;  // its place in recent_
    };
    Result<Entry> load(const std::string& path, ImageEncoding encoding);
    void evictBeyondBounds();

    std::size_t maxImages_;
    std::size_t maxTexelBytes_;
    std::map<Key, Cached> entries_;
    std::list<Key> recent_;  // most recently used first
    std::size_t texelBytes_ = 0;
    std::size_t filesRead_ = 0;
};

}  // namespace glint
