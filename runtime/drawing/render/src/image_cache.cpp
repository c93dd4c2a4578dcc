#include "image_cache.h"

#include "gl_context.h"

#include "io/png_image.h"

#include <algorithm>

namespace glint {
namespace {

// Texels of a 4-byte texture with its full mip chain: each level a quarter of the one above, 4/3 of the base.
std::size_t texelBytesOf(PixelSize size) {
    std::size_t bytes = 0;
    for (int w = size.width, h = size.height;; w = std::max(w / 2, 1), h = std::max(h / 2, 1)) {
        bytes += static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
        if (w == 1 && h == 1) break;
    }
    return bytes;
}

}  // namespace

ImageCache::~ImageCache() { clear(); }

void ImageCache::clear() {
    if (!gl::objectsAbandoned()) {
        for (auto& [key, cached] : entries_) {
            if (cached.entry) glDeleteTextures(1, &cached.entry.value().texture);
        }
    }
    entries_.clear();
    recent_.clear();
    texelBytes_ = 0;
}

void ImageCache::evictBeyondBounds() {
    // The entry just loaded is first in recent_ and stays, even when it alone is over the texel bound.
    while (entries_.size() > 1 && (entries_.size() > maxImages_ || texelBytes_ > maxTexelBytes_)) {
        const auto oldest = entries_.find(recent_.back());
        if (oldest->second.entry && !gl::objectsAbandoned()) glDeleteTextures(1, &oldest->second.entry.value().texture);
        texelBytes_ -= oldest->second.bytes;
        recent_.pop_back();
        entries_.erase(oldest);
    }
}

Result<ImageCache::Entry> ImageCache::load(const std::string& path, ImageEncoding encoding) {
    Key key(path, encoding);
    if (const auto found = entries_.find(key); found != entries_.end()) {
        recent_.splice(recent_.begin(), recent_, found->second.recent);
        return found->second.entry;
    }
    ++filesRead_;
    Result<Rgba8Image> image = readImage8(path);
    Cached cached{Error{""}, 0, {}};
    if (!image) {
        cached.entry = Error{image.error()};
    } else {
        Entry entry;
        entry.size = {image.value().width(), image.value().height()};
        glGenTextures(1, &entry.texture);
        const gl::UploadBinding binding(entry.texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        const GLint format = encoding == ImageEncoding::Srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
        glTexImage2D(GL_TEXTURE_2D, 0, format, entry.size.width, entry.size.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     image.value().data());
        glGenerateMipmap(GL_TEXTURE_2D);
        gl::setClampedSampling(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        cached.entry = entry;
        cached.bytes = texelBytesOf(entry.size);
    }
    recent_.push_front(key);
    cached.recent = recent_.begin();
    texelBytes_ += cached.bytes;
    const Result<Entry> result = cached.entry;
    entries_.emplace(std::move(key), std::move(cached));
    evictBeyondBounds();
    return result;
}

Result<GLuint> ImageCache::texture(const std::string& path, ImageEncoding encoding) {
    Result<Entry> entry = load(path, encoding);
    if (!entry) return Error{entry.error()};
    return entry.value().texture;
}

Result<PixelSize> ImageCache::size(const std::string& path, ImageEncoding encoding) {
    Result<Entry> entry = load(path, encoding);
    if (!entry) return Error{entry.error()};
    return entry.value().size;
}

}  // namespace glint
