#include "image_cache.h"

#include "gl_context.h"

#include "io/png_image.h"

namespace glint {

ImageCache::~ImageCache() { clear(); }

void ImageCache::clear() {
    if (!gl::objectsAbandoned()) {
        for (auto& [path, entry] : entries_) {
            if (entry) glDeleteTextures(1, &entry.value().texture);
        }
    }
    entries_.clear();
}

Result<ImageCache::Entry> ImageCache::load(const std::string& path, ImageEncoding encoding) {
    const std::pair key(path, encoding);
    if (const auto found = entries_.find(key); found != entries_.end()) return found->second;
    Result<Rgba8Image> image = readImage8(path);
    if (!image) return entries_.emplace(key, Error{image.error()}).first->second;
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
    return entries_.emplace(key, entry).first->second;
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
