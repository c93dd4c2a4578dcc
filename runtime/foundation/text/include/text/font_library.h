#pragma once
// Text shaping (HarfBuzz) and glyph rasterisation (FreeType) with the bundled DejaVu Sans, in each of its weights.
// Widgets measure and ellipsise text here; the renderer draws the glyphs from the atlas this library fills.
#include "text/font_weight.h"

#include <glint/Image.h>
#include <glint/Result.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <string_view>
#include <vector>

namespace glint {

struct ShapedGlyph {
    std::uint32_t glyphIndex = 0;
    float x = 0.0f;  // pen position of the glyph origin, pixels from the start of the run
    float y = 0.0f;  // baseline offset, pixels, y down
    float advance = 0.0f;     // how far the pen moves past it
    std::size_t cluster = 0;  // the byte offset of the first character it draws (HarfBuzz's cluster)
    bool rightToLeft = false; // it lies in a right-to-left run
};

struct ShapedText {
    std::vector<ShapedGlyph> glyphs;
    float width = 0.0f;    // advance of the whole run
    float ascent = 0.0f;   // above the baseline, pixels
    float descent = 0.0f;  // below the baseline, pixels (positive)
    int pixelSize = 0;
    FontWeight weight = FontWeight::Bold;  // the face the glyph indices belong to
};

// Where a glyph's coverage sits in the atlas, and where to put it relative to the pen position.
struct AtlasGlyph {
    int x = 0, y = 0, width = 0, height = 0;  // texels in the atlas
    int bearingX = 0, bearingY = 0;           // from the pen position to the bitmap's top-left, y up
};

class FontLibrary {
public:
    // The library with the bundled fonts, shared by every UI in the process.
    static std::shared_ptr<FontLibrary> shared();
    // Loads one face per weight: the files kFontFiles names, in `directory`.
    static Result<std::shared_ptr<FontLibrary>> load(const std::string& directory);

    // Shapes UTF-8 text (kerning and ligatures by HarfBuzz) as one line: the Unicode bidirectional algorithm
    // (UAX #9, ICU) splits it into runs of one direction, in a paragraph whose direction its first strong character
    // sets (left to right without one), or `rightToLeftParagraph` when the text is one line of a longer paragraph,
    // and the glyphs come left to right in the order the runs show. Invalid UTF-8 shapes as replacement glyphs.
    ShapedText shape(std::string_view utf8, int pixelSize, FontWeight weight,
                     std::optional<bool> rightToLeftParagraph = std::nullopt);
    // The x, from the start of the line shape() sets, of a caret standing before the byte offset of each of
    // `offsets` (ascending; utf8.size() is the end): the leading edge of the character there, the left edge in a
    // left-to-right run and the right edge in a right-to-left one, and an even share of a ligature's advance for an
    // offset inside one. The end stands at the trailing edge of the last character.
    std::vector<float> caretOffsets(std::string_view utf8, int pixelSize, FontWeight weight,
                                    std::span<const std::size_t> offsets);
    // Shapes `utf8`, cutting it and appending an ellipsis when it is wider than `maxWidth` pixels.
    ShapedText shapeFitting(std::string_view utf8, int pixelSize, FontWeight weight, float maxWidth);
    // Cuts whole code points off the end of `utf8` (and the spaces before the cut) until it and an ellipsis after
    // it fit `maxWidth`; the ellipsis alone, or nothing, when no cut fits.
    ShapedText shapeEllipsised(std::string_view utf8, int pixelSize, FontWeight weight, float maxWidth,
                               std::optional<bool> rightToLeftParagraph = std::nullopt);

    // Rasterises (once) and returns the glyph's place in the atlas; the atlas grows when full.
    AtlasGlyph glyph(std::uint32_t glyphIndex, int pixelSize, FontWeight weight);
    // The coverage atlas (one byte per texel in the red channel of each pixel's first byte) and a counter that
    // changes whenever it does, so the renderer re-uploads only then.
    const Image<std::uint8_t>& atlas() const { return atlas_; }
    std::uint64_t atlasVersion() const { return atlasVersion_; }

    ~FontLibrary();
    FontLibrary(const FontLibrary&) = delete;
    FontLibrary& operator=(const FontLibrary&) = delete;

private:
    struct Faces;
    FontLibrary();
    std::unique_ptr<Faces> faces_;
    std::mutex mutex_;
    Image<std::uint8_t> atlas_;
    std::uint64_t atlasVersion_ = 0;
    int shelfX_ = 0, shelfY_ = 0, shelfHeight_ = 0;
    std::map<std::tuple<FontWeight, std::uint32_t, int>, AtlasGlyph> glyphs_;
};

}  // namespace glint
