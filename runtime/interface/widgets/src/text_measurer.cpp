#include "widgets/text_measurer.h"

#include "text/font_library.h"

#include <cmath>

namespace glint {

FontTextMeasurer::FontTextMeasurer(std::shared_ptr<FontLibrary> fonts) : fonts_(std::move(fonts)) {}

MeasuredSize FontTextMeasurer::measure(std::string_view utf8, float fontSize) const {
    // Without fonts (they failed to load) or text, a line is as tall as the font size's usual line height.
    if (!fonts_ || utf8.empty()) return {0.0f, fontSize * 1.25f};
    const ShapedText shaped = fonts_->shape(utf8, static_cast<int>(std::lround(fontSize)));
    return {std::ceil(shaped.width), std::ceil(shaped.ascent + shaped.descent)};
}

std::vector<float> FontTextMeasurer::caretOffsets(std::string_view utf8, float fontSize,
                                                  std::span<const std::size_t> offsets) const {
    if (!fonts_) return std::vector<float>(offsets.size(), 0.0f);
    return fonts_->caretOffsets(utf8, static_cast<int>(std::lround(fontSize)), offsets);
}

std::shared_ptr<const TextMeasurer> bundledTextMeasurer() {
    static const std::shared_ptr<const TextMeasurer> measurer =
        std::make_shared<FontTextMeasurer>(FontLibrary::shared());
    return measurer;
}

}  // namespace glint
