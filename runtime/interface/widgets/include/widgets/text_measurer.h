#pragma once
// How big a line of text is set: what layout asks when a label or a button sizes itself to its text. Layout is
// handed one rather than reaching a process-wide font library, so that what a tree is measured with is the tree's
// to say (UiTree::text).
#include "text/paragraph.h"

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace glint {

// The size a widget asks for when its width or height is Auto.
struct MeasuredSize {
    float width = 0.0f;
    float height = 0.0f;
};

class TextMeasurer {
public:
    virtual ~TextMeasurer() = default;
    // The widest line's advance and the lines' height of `utf8` set in `style` no wider than `maxWidth` (a single
    // line takes its whole advance whatever the width), rounded up to whole pixels (text/paragraph.h).
    virtual MeasuredSize measure(std::string_view utf8, const ParagraphStyle& style,
                                 float maxWidth = kUnboundedWidth) const = 0;
    // The x of a caret before each byte offset of `offsets` (ascending, at grapheme cluster boundaries;
    // utf8.size() is the end), from where the line starts, as the renderer sets it (FontLibrary::caretOffsets).
    virtual std::vector<float> caretOffsets(std::string_view utf8, const ParagraphStyle& style,
                                            std::span<const std::size_t> offsets) const = 0;

    static constexpr float kUnboundedWidth = 1e9f;
};

// Measures with a font library's shaping (kerning and ligatures included), as the renderer sets the text.
class FontTextMeasurer final : public TextMeasurer {
public:
    explicit FontTextMeasurer(std::shared_ptr<FontLibrary> fonts);
    MeasuredSize measure(std::string_view utf8, const ParagraphStyle& style, float maxWidth) const override;
    std::vector<float> caretOffsets(std::string_view utf8, const ParagraphStyle& style,
                                    std::span<const std::size_t> offsets) const override;

private:
    std::shared_ptr<FontLibrary> fonts_;
};

struct Widget;
// How a label, a button or a text field sets its text: its size and weight, and a wrapping label's lines.
ParagraphStyle paragraphStyle(const Widget& widget);

// The bundled fonts' measurer (FontLibrary::shared), which every UI loaded from markup uses.
std::shared_ptr<const TextMeasurer> bundledTextMeasurer();

}  // namespace glint
