#include "draw_list.h"

#include "custom_widget_draw.h"

#include <glint/Color.h>

#include <algorithm>

namespace glint {
namespace {

constexpr glm::vec3 kAccentLinear{0.07f, 0.45f, 0.12f};  // the "on" colour of toggles and slider fills

glm::vec3 emissionOf(const Widget& widget) {
    return srgbToLinear(glm::vec3(widget.emission)) * widget.emissionStrength * widget.emission.a;
}

Material effectiveMaterial(const Widget& widget) {
    return widget.tint ? tinted(widget.material, *widget.tint) : widget.material;
}

// A circle of chrome: the knob of toggles and sliders.
LitSurface knob(Rect rect, float opacity) {
    Shape shape;
    shape.cornerRadius = 0.5f * std::min(rect.width, rect.height);
    shape.bevel = BevelProfile::Round;
    shape.bevelWidth = shape.cornerRadius;
    shape.curvature = 0.0f;
    return {rect, shape, *builtinMaterial("chrome"), opacity};
}

void addToggle(const Widget& w, float opacity, std::vector<DrawCommand>& out) {
    const Rect track = w.frame;
    Shape trackShape = w.shape;
    trackShape.cornerRadius = 0.5f * track.height;
    trackShape.curvature = 0.0f;
    Material trackMaterial = effectiveMaterial(w);
    if (w.checked) trackMaterial = tinted(*builtinMaterial("plastic"), w.tint.value_or(kAccentLinear / 0.45f));
    out.push_back(LitSurface{track, trackShape, trackMaterial, opacity});
    const float inset = 3.0f;
    const float size = track.height - 2.0f * inset;
    const float x = w.checked ? track.x + track.width - inset - size : track.x + inset;
    out.push_back(knob({x, track.y + inset, size, size}, opacity));
}

void addSlider(const Widget& w, float opacity, std::vector<DrawCommand>& out) {
    const Rect frame = w.frame;
    const float range = w.maximum - w.minimum;
    const float fraction = range > 0.0f ? std::clamp((w.value - w.minimum) / range, 0.0f, 1.0f) : 0.0f;
    const float thumb = frame.height;
    const float trackHeight = std::max(6.0f, 0.3f * frame.height);
    const Rect track{frame.x + 0.5f * thumb, frame.y + 0.5f * (frame.height - trackHeight),
                     std::max(frame.width - thumb, 0.0f), trackHeight};
    Shape trackShape = w.shape;
    trackShape.cornerRadius = 0.5f * trackHeight;
    trackShape.bevelWidth = 0.5f * trackHeight;
    out.push_back(LitSurface{track, trackShape, effectiveMaterial(w), opacity});
    const Rect filled{track.x, track.y, track.width * fraction, track.height};
    if (filled.width > 1.0f) {
        out.push_back(LitSurface{filled, trackShape, tinted(*builtinMaterial("plastic"), kAccentLinear / 0.45f), opacity});
    }
    out.push_back(knob({track.x + track.width * fraction - 0.5f * thumb, frame.y, thumb, thumb}, opacity));
}

void collect(const UiTree& tree, const Widget& w, float inheritedOpacity, std::vector<DrawCommand>& out) {
    if (!w.visible) return;
    const float opacity = inheritedOpacity * w.opacity;
    if (opacity <= 0.0f) return;
    if (w.lift > 0.0f && (w.drawsSurface || w.customType)) out.push_back(LiftShadow{w.frame, w.shape.cornerRadius, w.lift, opacity});
    switch (w.kind) {
        case WidgetKind::Toggle: addToggle(w, opacity, out); break;
        case WidgetKind::Slider: addSlider(w, opacity, out); break;
        case WidgetKind::Label:
            if (!w.text.empty()) out.push_back(TextRun{w.frame, w.text, w.fontSize, w.textColor, Alignment::Start, opacity});
            break;
        case WidgetKind::Image: out.push_back(ImageQuad{w.frame, w.source, opacity}); break;
        case WidgetKind::Model:
            out.push_back(ModelDraw{w.frame, w.source, effectiveMaterial(w), w.yawDegrees, w.pitchDegrees, opacity});
            break;
        case WidgetKind::Custom: addCustomWidget(tree, w, opacity, out); break;
        case WidgetKind::Button:
            out.push_back(LitSurface{w.frame, w.shape, effectiveMaterial(w), opacity, emissionOf(w)});
            if (!w.text.empty()) {
                out.push_back(TextRun{w.frame, w.text, w.fontSize, w.textColor, Alignment::Center, opacity});
            }
            break;
        default:
            if (w.drawsSurface) out.push_back(LitSurface{w.frame, w.shape, effectiveMaterial(w), opacity, emissionOf(w)});
            break;
    }
    if (&w == tree.input.focused) {
        const float radius = w.kind == WidgetKind::Toggle || w.kind == WidgetKind::Slider ? 0.5f * w.frame.height
                                                                                         : w.shape.cornerRadius;
        out.push_back(FocusRing{w.frame, radius, opacity});
    }
    for (const auto& child : w.children) collect(tree, *child, opacity, out);
}

}  // namespace

std::vector<DrawCommand> collectDrawList(const UiTree& tree) {
    std::vector<DrawCommand> commands;
    collect(tree, tree.root, 1.0f, commands);
    return commands;
}

}  // namespace glint
