#pragma once
// How big a line of text is set: what layout asks when a label or a button sizes itself to its text. Layout is
// handed one rather than reaching a process-wide font library, so that what a tree is measured with is the tree's
// to say (UiTree::text).
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace glint {

class FontLibrary;

// The size a widget asks for when its width or height is Auto.
struct MeasuredSize {
    float width = 0.0f;
    float height = 0.0f;
};

class TextMeasurer {
public:
    virtual ~TextMeasurer() = default;
    // The advance and line height of `utf8` set at `fontSize` pixels, rounded up to whole pixels.
    virtual MeasuredSize measure(std::string_view utf8, float fontSize) const = 0;
    // The x of a caret before each byte offset of `offsets` (ascending, at grapheme cluster boundaries;
    // utf8.size() is the end), from where the line starts, as the renderer sets it (FontLibrary::caretOffsets).
    virtual std::vector<float> caretOffsets(std::string_view utf8, float fontSize,
                                            std::span<const std::size_t> offsets) const = 0;
};

// Measures with a font library's shaping (kerning and ligatures included), as the renderer sets the text.
class FontTextMeasurer final : public TextMeasurer {
public:
    explicit FontTextMeasurer(std::shared_ptr<FontLibrary> fonts);
    MeasuredSize measure(std::string_view utf8, float fontSize) const override;
    std::vector<float> caretOffsets(std::string_view utf8, float fontSize,
                                    std::span<const std::size_t> offsets) const override;

private:
    std::shared_ptr<FontLibrary> fonts_;
};

// The bundled fonts' measurer (FontLibrary::shared), which every UI loaded from markup uses.
std::shared_ptr<const TextMeasurer> bundledTextMeasurer();

}  // namespace glint
