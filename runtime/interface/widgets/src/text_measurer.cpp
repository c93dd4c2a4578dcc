#include "widgets/text_measurer.h"

#include "text/font_library.h"
#include "widgets/widget.h"

#include <cmath>

namespace glint {

FontTextMeasurer::FontTextMeasurer(std::shared_ptr<FontLibrary> fonts) : fonts_(std::move(fonts)) {}

MeasuredSize FontTextMeasurer::measure(std::string_view utf8, const ParagraphStyle& style, float maxWidth) const {
    // Without fonts (they failed to load) or text, a line is as tall as the font size's usual line height.
    if (!fonts_ || utf8.empty()) return {0.0f, static_cast<float>(style.pixelSize) * 1.25f * style.lineHeight};
    // One line measures its whole advance, which the renderer cuts with an ellipsis where the width is less.
    const Paragraph set = setParagraph(*fonts_, utf8, style.maxLines == 1 ? kUnboundedWidth : maxWidth, style);
    return {std::ceil(set.width), std::ceil(set.height())};
}

std::vector<float> FontTextMeasurer::caretOffsets(std::string_view utf8, const ParagraphStyle& style,
                                                  std::span<const std::size_t> offsets) const {
    if (!fonts_) return std::vector<float>(offsets.size(), 0.0f);
    return fonts_->caretOffsets(utf8, style.pixelSize, style.weight, offsets);
}

ParagraphStyle paragraphStyle(const Widget& widget) {
    const bool wraps = widget.kind == WidgetKind::Label && widget.wrap;
    return {static_cast<int>(std::lround(widget.fontSize)), widget.fontWeight,
            wraps ? static_cast<int>(widget.maxLines) : 1, widget.kind == WidgetKind::Label ? widget.lineHeight : 1.0f};
}

std::shared_ptr<const TextMeasurer> bundledTextMeasurer() {
    static const std::shared_ptr<const TextMeasurer> measurer =
        std::make_shared<FontTextMeasurer>(FontLibrary::shared());
    return measurer;
}

}  // namespace glint
