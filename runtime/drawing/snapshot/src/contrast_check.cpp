#include "snapshot/contrast_check.h"

#include "markup/ui_internals.h"
#include "widgets/text_measurer.h"

#include <glint/Color.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace glint {
namespace {

double contrastRatio(double a, double b) { return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05); }

std::string hexOf(glm::vec3 linear) {
    char text[8];
    const auto byte = [](float v) {
        return static_cast<unsigned>(std::lround(std::clamp(linearToSrgb(v), 0.0f, 1.0f) * 255.0f));
    };
    std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(linear.r), byte(linear.g), byte(linear.b));
    return text;
}

std::string ratioOf(double contrast) {
    char text[16];
    std::snprintf(text, sizeof text, "%.2f:1", contrast);
    return text;
}

// The mean relative luminance of the frame's pixels over `box` (UI units, drawn `scale` pixels large).
double meanLuminance(const Rgba8Image& frame, Rect box, float scale) {
    const int x0 = std::clamp(static_cast<int>(std::floor(box.x * scale)), 0, frame.width());
    const int y0 = std::clamp(static_cast<int>(std::floor(box.y * scale)), 0, frame.height());
    const int x1 = std::clamp(static_cast<int>(std::ceil((box.x + box.width) * scale)), x0, frame.width());
    const int y1 = std::clamp(static_cast<int>(std::ceil((box.y + box.height) * scale)), y0, frame.height());
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const Rgba8 p = frame.at(x, y);
            sum += relativeLuminance(srgbToLinear(glm::vec3(p.r, p.g, p.b) / 255.0f));
        }
    }
    const int count = (x1 - x0) * (y1 - y0);
    return count > 0 ? sum / count : 0.0;
}

// The box the text is set in: its lines' advance by their height at the width the widget gives them, placed in
// the widget's frame as the renderer places it (centred vertically, across by the widget's text-align).
Rect textBox(const Widget& widget, const TextMeasurer& measurer) {
    const Rect& frame = widget.frame;
    const float inset = widget.kind == WidgetKind::TextField ? widget.padding : 0.0f;
    const float room = std::max(frame.width - 2.0f * inset, 0.0f);
    const MeasuredSize measured = measurer.measure(widget.text, paragraphStyle(widget), room);
    const float width = std::min(measured.width, room);
    float x = frame.x + inset;
    if (widget.textAlignment == Alignment::Center) x += 0.5f * (room - width);
    if (widget.textAlignment == Alignment::End) x += room - width;
    return {x, frame.y + 0.5f * (frame.height - measured.height), width, measured.height};
}

bool hasGuardedText(const Widget& widget) {
    const bool textKind = widget.kind == WidgetKind::Label || widget.kind == WidgetKind::Button ||
                          widget.kind == WidgetKind::TextField;
    return textKind && widget.visible && !widget.text.empty() && widget.relief == TextRelief::None &&
           widget.textColor.a > 0.0f;
}

// Each widget with the glass its text lies on: the nearest widget around it, itself included, that draws a surface,
// when that surface is glass (null on an opaque surface or on none).
void forEachWidget(Widget& widget, const Widget* glass, const std::function<void(Widget&, const Widget*)>& visit) {
    const bool surface = widget.drawsSurface || widget.kind == WidgetKind::Button || widget.kind == WidgetKind::TextField;
    if (surface) glass = widget.surfaceMaterial().transmission > 0.0f ? &widget : nullptr;
    visit(widget, glass);
    for (auto& child : widget.children) forEachWidget(*child, glass, visit);
}

// What the glass beneath a text under 4.5:1 does about it, by its variant.
std::string glassRemark(const Widget& glass) {
    switch (glass.glassVariant) {
        case GlassVariant::None: return "; the glass beneath has no variant and no veil (variant=\"regular\" veils it for its text)";
        case GlassVariant::Clear: return "; the clear glass beneath has no veil (variant=\"regular\" veils it for its text)";
        case GlassVariant::Regular:
        case GlassVariant::Tinted: break;
    }
    return std::string("; the ") + (glass.glassVariant == GlassVariant::Regular ? "regular" : "tinted") +
           " glass beneath veils itself over the mean of its whole backdrop for its first text, which this part of it "
           "or this text does not match";
}

}  // namespace

LegibilityDecision decideLegibility(glm::vec3 textLinear, double backdrop, double target) {
    LegibilityDecision decision;
    const double luminance = relativeLuminance(glm::min(textLinear, glm::vec3(1.0f)));
    decision.contrast = contrastRatio(luminance, backdrop);
    if (decision.contrast >= target) return decision;
    const bool lighter = luminance >= backdrop;
    const double wanted = lighter ? target * (backdrop + 0.05) - 0.05 : (backdrop + 0.05) / target - 0.05;
    if (lighter && wanted <= 1.0) {
        const float k = static_cast<float>((wanted - luminance) / std::max(1.0 - luminance, 1e-6));
        decision.toned = true;
        decision.tonedColor = textLinear + (glm::vec3(1.0f) - textLinear) * k;
        return decision;
    }
    if (!lighter && wanted >= 0.0) {
        decision.toned = true;
        decision.tonedColor = textLinear * static_cast<float>(wanted / std::max(luminance, 1e-6));
        return decision;
    }
    decision.darkBacking = lighter;
    const double backing = lighter ? 0.0 : 1.0;
    const double needed = lighter ? (luminance + 0.05) / target - 0.05 : target * (luminance + 0.05) - 0.05;
    decision.backingAlpha = std::clamp((backdrop - needed) / (backdrop - backing), 0.0, 1.0);
    return decision;
}

std::vector<Diagnostic> checkContrast(HeadlessScene& scene) {
    std::vector<Diagnostic> warnings;
    if (!scene.ready()) return warnings;
    UiTree& tree = UiInternals::tree(*scene.ui);
    struct Measured {
        Widget* widget;
        float alpha;          // its text's
        const Widget* glass;  // the glass it lies on, if any
    };
    std::vector<Measured> texts;
    forEachWidget(tree.root, nullptr, [&](Widget& widget, const Widget* glass) {
        if (!hasGuardedText(widget)) return;
        texts.push_back({&widget, widget.textColor.a, glass});
        // The frame shows what lies behind the text; glass veiled for it keeps its veil, which ignores the alpha.
        widget.textColor.a = 0.0f;
    });
    const Result<bool> drawn = scene.renderer->render(*scene.ui, *scene.lighting);
    const Rgba8Image frame = drawn ? scene.renderer->readPixels() : Rgba8Image{};
    for (const Measured& text : texts) text.widget->textColor.a = text.alpha;
    if (frame.empty() || !tree.text) return warnings;
    const float scale = static_cast<float>(frame.width()) / static_cast<float>(std::max(scene.ui->declaredSize().width, 1));
    const bool frameGuard = scene.ui->display().legibilityGuard;
    for (const auto& [widget, alpha, glass] : texts) {
        const glm::vec3 colour = srgbToLinear(glm::vec3(widget->textColor));
        const double backdrop = meanLuminance(frame, textBox(*widget, *tree.text), scale);
        const LegibilityDecision decision = decideLegibility(colour, backdrop);
        if (decision.contrast >= kLegibleContrast) continue;
        char measured[64];
        std::snprintf(measured, sizeof measured, "%.3f", backdrop);
        std::string message = "contrast " + ratioOf(decision.contrast) + " of the text '" + widget->text + "' (" +
                              hexOf(colour) + ") against what is drawn behind it (mean luminance " + measured +
                              "), under 4.5:1: ";
        if (!frameGuard || !widget->legibilityGuard) {
            message += std::string(frameGuard ? "legibility-guard=\"false\" on it" : "<ui legibility-guard=\"false\">") +
                       " leaves it so";
        } else if (decision.toned) {
            message += "the legibility guard draws it in " + hexOf(decision.tonedColor) + ", which has " +
                       ratioOf(kLegibleContrast);
        } else {
            char opacity[16];
            std::snprintf(opacity, sizeof opacity, "%.0f%%", 100.0 * decision.backingAlpha);
            message += std::string("the legibility guard draws a ") + (decision.darkBacking ? "shadow" : "pale glow") +
                       " at " + opacity + " behind its letters";
        }
        if (glass) message += glassRemark(*glass);
        // A widget made in C++ has no place in a file: its warning names none.
        const auto place = tree.widgetPlaces.find(widget->key);
        Diagnostic warning = place != tree.widgetPlaces.end() ? place->second : Diagnostic{};
        warning.severity = Severity::Warning;
        warning.message = std::move(message);
        warnings.push_back(std::move(warning));
    }
    return warnings;
}

}  // namespace glint
