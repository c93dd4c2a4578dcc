#pragma once
// Images of linear radiance and their views. Pipeline stages read a const view and write into a
// caller-owned view, so that a stage allocates nothing per call (see docs/lighting.md).
#include <glm/vec3.hpp>

#include <cassert>
#include <cstddef>
#include <vector>

namespace glint {

// A window onto pixels owned elsewhere. `rowStride` counts pixels, not bytes.
template <typename Pixel>
class ImageView {
public:
    ImageView() = default;
    ImageView(Pixel* pixels, int width, int height, std::ptrdiff_t rowStride)
        : pixels_(pixels), width_(width), height_(height), rowStride_(rowStride) {}

    int width() const { return width_; }
    int height() const { return height_; }
    std::ptrdiff_t rowStride() const { return rowStride_; }
    bool empty() const { return width_ <= 0 || height_ <= 0; }

    Pixel* row(int y) const {
        assert(y >= 0 && y < height_);
        return pixels_ + y * rowStride_;
    }
    Pixel& at(int x, int y) const {
        assert(x >= 0 && x < width_);
        return row(y)[x];
    }
    // A view is convertible to its read-only form, never the other way.
    operator ImageView<const Pixel>() const { return {pixels_, width_, height_, rowStride_}; }

private:
    Pixel* pixels_ = nullptr;
    int width_ = 0;
    int height_ = 0;
    std::ptrdiff_t rowStride_ = 0;
};

// A tightly packed image that owns its pixels.
template <typename Pixel>
class Image {
public:
    Image() = default;
    Image(int width, int height, Pixel fill = Pixel{})
        : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height, fill) {}

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return pixels_.empty(); }

    Pixel& at(int x, int y) { return pixels_[index(x, y)]; }
    const Pixel& at(int x, int y) const { return pixels_[index(x, y)]; }
    Pixel* data() { return pixels_.data(); }
    const Pixel* data() const { return pixels_.data(); }

    ImageView<Pixel> view() { return {pixels_.data(), width_, height_, width_}; }
    ImageView<const Pixel> view() const { return {pixels_.data(), width_, height_, width_}; }

private:
    std::size_t index(int x, int y) const {
        assert(x >= 0 && x < width_ && y >= 0 && y < height_);
        return static_cast<std::size_t>(y) * width_ + x;
    }
    int width_ = 0;
    int height_ = 0;
    std::vector<Pixel> pixels_;
};

// 8-bit sRGB-encoded colour with alpha: what a display or a PNG holds.
struct Rgba8 {
    unsigned char r = 0, g = 0, b = 0, a = 0;
    bool operator==(const Rgba8&) const = default;
};
using Rgba8Image = Image<Rgba8>;

// Linear RGB radiance, scene-referred (an HDR probe keeps its absolute values; see CONVENTIONS.md).
using RadianceImage = Image<glm::vec3>;
using RadianceView = ImageView<const glm::vec3>;
using MutableRadianceView = ImageView<glm::vec3>;

}  // namespace glint
