#include "text/font_library.h"

#include "text/asset_directory.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <hb-ft.h>
#include <hb.h>
#include <unicode/ubidi.h>
#include <unicode/uchar.h>
#include <unicode/utf8.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace glint {

// One weight's face: FreeType's for rasterising and HarfBuzz's font over it for shaping.
struct Face {
    FT_Face face = nullptr;
    hb_font_t* shaper = nullptr;
    int currentPixelSize = 0;

    // FreeType holds one size per face; shaping and rasterising both set it before use.
    void setPixelSize(int pixelSize) {
        if (pixelSize == currentPixelSize) return;
        FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelSize));
        hb_ft_font_changed(shaper);
        currentPixelSize = pixelSize;
    }
};

struct FontLibrary::Faces {
    FT_Library freetype = nullptr;
    std::array<Face, kFontFiles.size()> byWeight{};  // in FontWeight's order

    Face& operator[](FontWeight weight) { return byWeight[static_cast<std::size_t>(weight)]; }

    ~Faces() {
        for (Face& face : byWeight) {
            if (face.shaper) hb_font_destroy(face.shaper);
            if (face.face) FT_Done_Face(face.face);
        }
        if (freetype) FT_Done_FreeType(freetype);
    }
};

namespace {
constexpr int kAtlasWidth = 1024;
constexpr int kGlyphPadding = 1;  // keeps bilinear taps of neighbours apart
}  // namespace

FontLibrary::FontLibrary() : faces_(std::make_unique<Faces>()), atlas_(kAtlasWidth, 256, 0) {}
FontLibrary::~FontLibrary() = default;

Result<std::shared_ptr<FontLibrary>> FontLibrary::load(const std::string& directory) {
    std::shared_ptr<FontLibrary> library(new FontLibrary());
    Faces& faces = *library->faces_;
    if (FT_Init_FreeType(&faces.freetype) != 0) return Error{"cannot initialise FreeType"};
    for (std::size_t weight = 0; weight < kFontFiles.size(); ++weight) {
        const std::string path = directory + "/" + std::string(kFontFiles[weight]);
        Face& face = faces.byWeight[weight];
        if (FT_New_Face(faces.freetype, path.c_str(), 0, &face.face) != 0) return Error{"cannot load font '" + path + "'"};
        face.shaper = hb_ft_font_create_referenced(face.face);
        hb_ft_font_set_load_flags(face.shaper, FT_LOAD_DEFAULT | FT_LOAD_TARGET_LIGHT);
        face.setPixelSize(16);
    }
    return library;
}

std::shared_ptr<FontLibrary> FontLibrary::shared() {
    static const std::shared_ptr<FontLibrary> library = []() -> std::shared_ptr<FontLibrary> {
        const AssetDirectory& assets = assetDirectory();
        if (assets.path.empty()) return nullptr;
        Result<std::shared_ptr<FontLibrary>> loaded = load(assets.path);
        return loaded ? loaded.value() : nullptr;
    }();
    return library;
}

namespace {

// A run of one direction, in bytes of the text, in the order the line shows the runs (left to right).
struct DirectionalRun {
    std::size_t begin = 0;
    std::size_t length = 0;
    bool rightToLeft = false;
};

// The runs the bidirectional algorithm finds. ICU reads UTF-16: the text is converted with a map from each UTF-16
// unit back to its byte, so that the runs come back in bytes. Text with no right-to-left character is one run.
std::vector<DirectionalRun> directionalRuns(std::string_view utf8, std::optional<bool> rightToLeftParagraph) {
    std::u16string units;
    std::vector<std::size_t> byteOf;  // per UTF-16 unit, and one for the end
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(utf8.data());
    const int32_t length = static_cast<int32_t>(utf8.size());
    bool anyRightToLeft = false;
    for (int32_t at = 0; at < length;) {
        const int32_t start = at;
        UChar32 c = 0;
        U8_NEXT(bytes, at, length, c);
        if (c < 0) c = 0xFFFD;
        const UCharDirection direction = u_charDirection(c);
        anyRightToLeft |= direction == U_RIGHT_TO_LEFT || direction == U_RIGHT_TO_LEFT_ARABIC;
        if (c > 0xFFFF) {
            units.push_back(static_cast<char16_t>(U16_LEAD(c)));
            units.push_back(static_cast<char16_t>(U16_TRAIL(c)));
            byteOf.push_back(static_cast<std::size_t>(start));
            byteOf.push_back(static_cast<std::size_t>(start));
        } else {
            units.push_back(static_cast<char16_t>(c));
            byteOf.push_back(static_cast<std::size_t>(start));
        }
    }
    byteOf.push_back(utf8.size());
    if (!anyRightToLeft && !rightToLeftParagraph.value_or(false)) return {{0, utf8.size(), false}};
    UErrorCode status = U_ZERO_ERROR;
    UBiDi* bidi = ubidi_open();
    ubidi_setPara(bidi, reinterpret_cast<const UChar*>(units.data()), static_cast<int32_t>(units.size()),
                  rightToLeftParagraph ? static_cast<UBiDiLevel>(*rightToLeftParagraph ? 1 : 0) : UBIDI_DEFAULT_LTR,
                  nullptr, &status);
    const int32_t runCount = U_SUCCESS(status) ? ubidi_countRuns(bidi, &status) : 0;
    std::vector<DirectionalRun> runs;
    for (int32_t i = 0; U_SUCCESS(status) && i < runCount; ++i) {
        int32_t start = 0, count = 0;
        const UBiDiDirection direction = ubidi_getVisualRun(bidi, i, &start, &count);
        const std::size_t begin = byteOf[static_cast<std::size_t>(start)];
        runs.push_back({begin, byteOf[static_cast<std::size_t>(start + count)] - begin, direction == UBIDI_RTL});
    }
    ubidi_close(bidi);
    if (U_FAILURE(status) || runs.empty()) return {{0, utf8.size(), false}};
    return runs;
}

}  // namespace

ShapedText FontLibrary::shape(std::string_view utf8, int pixelSize, FontWeight weight,
                              std::optional<bool> rightToLeftParagraph) {
    std::lock_guard lock(mutex_);
    pixelSize = std::clamp(pixelSize, 1, 512);
    Face& face = (*faces_)[weight];
    face.setPixelSize(pixelSize);
    ShapedText shaped;
    shaped.pixelSize = pixelSize;
    shaped.weight = weight;
    float pen = 0.0f;
    for (const DirectionalRun& run : directionalRuns(utf8, rightToLeftParagraph)) {
        hb_buffer_t* buffer = hb_buffer_create();
        // The whole text is the context (for joining across a run's ends); clusters are byte offsets into it.
        hb_buffer_add_utf8(buffer, utf8.data(), static_cast<int>(utf8.size()), static_cast<unsigned>(run.begin),
                           static_cast<int>(run.length));
        hb_buffer_set_direction(buffer, run.rightToLeft ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
        hb_buffer_guess_segment_properties(buffer);
        hb_shape(face.shaper, buffer, nullptr, 0);
        unsigned count = 0;
        const hb_glyph_info_t* infos = hb_buffer_get_glyph_infos(buffer, &count);
        const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);
        for (unsigned i = 0; i < count; ++i) {
            // HarfBuzz positions are in 26.6 fixed point when the font comes from FreeType.
            const float advance = static_cast<float>(positions[i].x_advance) / 64.0f;
            shaped.glyphs.push_back({infos[i].codepoint, pen + static_cast<float>(positions[i].x_offset) / 64.0f,
                                     -static_cast<float>(positions[i].y_offset) / 64.0f, advance, infos[i].cluster,
                                     run.rightToLeft});
            pen += advance;
        }
        hb_buffer_destroy(buffer);
    }
    shaped.width = pen;
    const FT_Size_Metrics& metrics = face.face->size->metrics;
    shaped.ascent = static_cast<float>(metrics.ascender) / 64.0f;
    shaped.descent = -static_cast<float>(metrics.descender) / 64.0f;
    return shaped;
}

std::vector<float> FontLibrary::caretOffsets(std::string_view utf8, int pixelSize, FontWeight weight,
                                            std::span<const std::size_t> offsets) {
    const ShapedText shaped = shape(utf8, pixelSize, weight);
    // Each cluster's extent on the line: [left, right] over its glyphs, the pen before each glyph's advance.
    struct Cluster {
        std::size_t begin = 0;
        float left = 0.0f, right = 0.0f;
        bool rightToLeft = false;
    };
    std::vector<Cluster> clusters;
    for (const ShapedGlyph& g : shaped.glyphs) {
        const float pen = g.x;  // x_offset moves ink, not the pen; close enough for a caret's place
        const auto found = std::find_if(clusters.begin(), clusters.end(),
                                        [&](const Cluster& c) { return c.begin == g.cluster; });
        if (found == clusters.end()) {
            clusters.push_back({g.cluster, pen, pen + g.advance, g.rightToLeft});
        } else {
            found->left = std::min(found->left, pen);
            found->right = std::max(found->right, pen + g.advance);
        }
    }
    std::sort(clusters.begin(), clusters.end(), [](const Cluster& a, const Cluster& b) { return a.begin < b.begin; });
    std::vector<float> carets;
    carets.reserve(offsets.size());
    for (const std::size_t offset : offsets) {
        if (clusters.empty()) {
            carets.push_back(0.0f);
            continue;
        }
        // The cluster holding the offset; the end is the last one's trailing edge.
        const bool atEnd = offset >= utf8.size();
        auto holding = std::upper_bound(clusters.begin(), clusters.end(), offset,
                                        [](std::size_t at, const Cluster& c) { return at < c.begin; });
        if (holding != clusters.begin()) --holding;
        const std::size_t next = holding + 1 == clusters.end() ? utf8.size() : (holding + 1)->begin;
        const float share = atEnd ? 1.0f
                                  : static_cast<float>(offset - std::min(offset, holding->begin)) /
                                        static_cast<float>(std::max<std::size_t>(next - holding->begin, 1));
        const float width = holding->right - holding->left;
        carets.push_back(holding->rightToLeft ? holding->right - share * width : holding->left + share * width);
    }
    return carets;
}

ShapedText FontLibrary::shapeFitting(std::string_view utf8, int pixelSize, FontWeight weight, float maxWidth) {
    ShapedText full = shape(utf8, pixelSize, weight);
    if (full.width <= maxWidth) return full;
    return shapeEllipsised(utf8, pixelSize, weight, maxWidth);
}

ShapedText FontLibrary::shapeEllipsised(std::string_view utf8, int pixelSize, FontWeight weight, float maxWidth,
                                        std::optional<bool> rightToLeftParagraph) {
    // Cut whole code points (never inside a UTF-8 sequence) until the text and the ellipsis fit.
    std::string text(utf8);
    while (!text.empty()) {
        while (!text.empty() && text.back() == ' ') text.pop_back();
        ShapedText cut = shape(text + "\u2026", pixelSize, weight, rightToLeftParagraph);
        if (cut.width <= maxWidth) return cut;
        // Drop continuation bytes (10xxxxxx), then the lead byte of that code point.
        while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
        if (!text.empty()) text.pop_back();
    }
    ShapedText ellipsis = shape("\u2026", pixelSize, weight, rightToLeftParagraph);
    if (ellipsis.width <= maxWidth) return ellipsis;
    ShapedText none{{}, 0.0f, ellipsis.ascent, ellipsis.descent, ellipsis.pixelSize, weight};
    return none;
}

AtlasGlyph FontLibrary::glyph(std::uint32_t glyphIndex, int pixelSize, FontWeight weight) {
    std::lock_guard lock(mutex_);
    const auto key = std::make_tuple(weight, glyphIndex, pixelSize);
    if (const auto found = glyphs_.find(key); found != glyphs_.end()) return found->second;

    Face& face = (*faces_)[weight];
    face.setPixelSize(pixelSize);
    AtlasGlyph placed;
    if (FT_Load_Glyph(face.face, glyphIndex, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
        const FT_GlyphSlot slot = face.face->glyph;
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
