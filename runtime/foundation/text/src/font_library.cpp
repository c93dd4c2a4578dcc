#include "text/font_library.h"

#include "text/asset_directory.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace glint {

struct FontLibrary::Faces {
    FT_Library freetype = nullptr;
    FT_Face face = nullptr;
    hb_font_t* shaper = nullptr;
    int currentPixelSize = 0;

    ~Faces() {
        if (shaper) hb_font_destroy(shaper);
        if (face) FT_Done_Face(face);
        if (freetype) FT_Done_FreeType(freetype);
    }

    // FreeType holds one size per face; shaping and rasterising both set it before use.
    void setPixelSize(int pixelSize) {
        if (pixelSize == currentPixelSize) return;
        FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelSize));
        hb_ft_font_changed(shaper);
        currentPixelSize = pixelSize;
    }
};

namespace {
constexpr int kAtlasWidth = 1024;
constexpr int kGlyphPadding = 1;  // keeps bilinear taps of neighbours apart
}  // namespace

FontLibrary::FontLibrary() : faces_(std::make_unique<Faces>()), atlas_(kAtlasWidth, 256, 0) {}
FontLibrary::~FontLibrary() = default;

Result<std::shared_ptr<FontLibrary>> FontLibrary::load(const std::string& fontPath) {
    std::shared_ptr<FontLibrary> library(new FontLibrary());
    Faces& faces = *library->faces_;
    if (FT_Init_FreeType(&faces.freetype) != 0) return Error{"cannot initialise FreeType"};
    if (FT_New_Face(faces.freetype, fontPath.c_str(), 0, &faces.face) != 0) {
        return Error{"cannot load font '" + fontPath + "'"};
    }
    faces.shaper = hb_ft_font_create_referenced(faces.face);
    hb_ft_font_set_load_flags(faces.shaper, FT_LOAD_DEFAULT | FT_LOAD_TARGET_LIGHT);
    faces.setPixelSize(16);
    return library;
}

std::shared_ptr<FontLibrary> FontLibrary::shared() {
    static const std::shared_ptr<FontLibrary> library = []() -> std::shared_ptr<FontLibrary> {
        const AssetDirectory& assets = assetDirectory();
        if (assets.path.empty()) return nullptr;
        Result<std::shared_ptr<FontLibrary>> loaded = load(assets.path + "/" + kDefaultFontFile);
        return loaded ? loaded.value() : nullptr;
    }();
    return library;
}

ShapedText FontLibrary::shape(std::string_view utf8, int pixelSize) {
    std::lock_guard lock(mutex_);
    pixelSize = std::clamp(pixelSize, 1, 512);
    faces_->setPixelSize(pixelSize);
    hb_buffer_t* buffer = hb_buffer_create();
    hb_buffer_add_utf8(buffer, utf8.data(), static_cast<int>(utf8.size()), 0, static_cast<int>(utf8.size()));
    hb_buffer_guess_segment_properties(buffer);
    hb_shape(faces_->shaper, buffer, nullptr, 0);

    unsigned count = 0;
    const hb_glyph_info_t* infos = hb_buffer_get_glyph_infos(buffer, &count);
    const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);
    ShapedText shaped;
    shaped.pixelSize = pixelSize;
    float pen = 0.0f;
    for (unsigned i = 0; i < count; ++i) {
        // HarfBuzz positions are in 26.6 fixed point when the font comes from FreeType.
        shaped.glyphs.push_back({infos[i].codepoint, pen + static_cast<float>(positions[i].x_offset) / 64.0f,
                                 -static_cast<float>(positions[i].y_offset) / 64.0f});
        pen += static_cast<float>(positions[i].x_advance) / 64.0f;
    }
    hb_buffer_destroy(buffer);
    shaped.width = pen;
    const FT_Size_Metrics& metrics = faces_->face->size->metrics;
    shaped.ascent = static_cast<float>(metrics.ascender) / 64.0f;
    shaped.descent = -static_cast<float>(metrics.descender) / 64.0f;
    return shaped;
}

ShapedText FontLibrary::shapeFitting(std::string_view utf8, int pixelSize, float maxWidth) {
    ShapedText full = shape(utf8, pixelSize);
    if (full.width <= maxWidth) return full;
    // Cut whole code points (never inside a UTF-8 sequence) until the text and the ellipsis fit.
    std::string text(utf8);
    while (!text.empty()) {
        // Drop continuation bytes (10xxxxxx), then the lead byte of that code point.
        while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
        if (!text.empty()) text.pop_back();
        while (!text.empty() && text.back() == ' ') text.pop_back();
        ShapedText cut = shape(text + "\u2026", pixelSize);
        if (cut.width <= maxWidth) return cut;
    }
    ShapedText ellipsis = shape("\u2026", pixelSize);
    return ellipsis.width <= maxWidth ? ellipsis : ShapedText{{}, 0.0f, full.ascent, full.descent, pixelSize};
}

AtlasGlyph FontLibrary::glyph(std::uint32_t glyphIndex, int pixelSize) {
    std::lock_guard lock(mutex_);
    const auto key = std::make_pair(glyphIndex, pixelSize);
    if (const auto found = glyphs_.find(key); found != glyphs_.end()) return found->second;

    faces_->setPixelSize(pixelSize);
    AtlasGlyph placed;
    if (FT_Load_Glyph(faces_->face, glyphIndex, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
        const FT_GlyphSlot slot = faces_->face->glyph;
        const FT_Bitmap& bitmap = slot->bitmap;
        const int width = static_cast<int>(bitmap.width), height = static_cast<int>(bitmap.rows);
        if (shelfX_ + width + kGlyphPadding > atlas_.width()) {
            shelfX_ = 0;
            shelfY_ += shelfHeight_ + kGlyphPadding;
            shelfHeight_ = 0;
        }
        while (shelfY_ + height + kGlyphPadding > atlas_.height()) {
            // Grow downwards; glyphs already placed keep their texel positions.
            Image<std::uint8_t> grown(atlas_.width(), atlas_.height() * 2, 0);
            std::memcpy(grown.data(), atlas_.data(), static_cast<std::size_t>(atlas_.width()) * atlas_.height());
            atlas_ = std::move(grown);
        }
        for (int row = 0; row < height; ++row) {
            std::memcpy(&atlas_.at(shelfX_, shelfY_ + row), bitmap.buffer + row * bitmap.pitch,
                        static_cast<std::size_t>(width));
        }
        placed = {shelfX_, shelfY_, width, height, slot->bitmap_left, slot->bitmap_top};
        shelfX_ += width + kGlyphPadding;
        shelfHeight_ = std::max(shelfHeight_, height);
        ++atlasVersion_;
    }
    glyphs_[key] = placed;
    return placed;
}

}  // namespace glint
