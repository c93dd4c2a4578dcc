#include "widgets/ui_scale.h"

#include <algorithm>
#include <type_traits>
#include <variant>

namespace glint {
namespace {

Rect scaled(const Rect& r, const UiTransform& t) {
    return {r.x * t.scale + t.offsetX, r.y * t.scale + t.offsetY, r.width * t.scale, r.height * t.scale};
}

void scaleSurface(LitSurface& s, const UiTransform& t) {
    s.rect = scaled(s.rect, t);
    s.shape.cornerRadius *= t.scale;
    s.shape.bevelWidth *= t.scale;
    s.material.bumpDepth *= t.scale;
}

}  // namespace

ScaledArea scaledArea(ScalePolicy policy, PixelSize declared, PixelSize framebuffer, float devicePixelRatio) {
    const float width = static_cast<float>(framebuffer.width), height = static_cast<float>(framebuffer.height);
    switch (policy) {
        case ScalePolicy::Fit: {
            const float declaredWidth = static_cast<float>(std::max(declared.width, 1));
            const float declaredHeight = static_cast<float>(std::max(declared.height, 1));
            const float scale = std::min(width / declaredWidth, height / declaredHeight);
            return {{0.0f, 0.0f, declaredWidth, declaredHeight},
                    {scale, 0.5f * (width - scale * declaredWidth), 0.5f * (height - scale * declaredHeight)}};
        }
        case ScalePolicy::Device: {
            const float ratio = devicePixelRatio > 0.0f ? devicePixelRatio : 1.0f;
            return {{0.0f, 0.0f, width / ratio, height / ratio}, {ratio, 0.0f, 0.0f}};
        }
        case ScalePolicy::None: break;
    }
    return {{0.0f, 0.0f, width, height}, {}};
}

void toFramebufferPixels(std::vector<DrawCommand>& commands, const UiTransform& transform) {
    if (transform == UiTransform{}) return;
    const float s = transform.scale;
    for (DrawCommand& command : commands) {
        std::visit(
            [&](auto& c) {
                using T = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<T, LitSurface>) {
                    scaleSurface(c, transform);
                } else if constexpr (std::is_same_v<T, GlassGroupDraw>) {
                    for (LitSurface& member : c.members) scaleSurface(member, transform);
                    c.spacing *= s;
                } else if constexpr (std::is_same_v<T, LiftShadow>) {
                    c.rect = scaled(c.rect, transform);
                    c.cornerRadius *= s;
                    c.lift *= s;
                } else if constexpr (std::is_same_v<T, TextRun>) {
                    c.box = scaled(c.box, transform);
                    c.fontSize *= s;
                    if (c.relief) {
                        c.relief->depth *= s;
                        scaleSurface(c.relief->surface, transform);
                    }
                } else if constexpr (std::is_same_v<T, FocusRing> || std::is_same_v<T, FlatFill>) {
                    c.rect = scaled(c.rect, transform);
                    c.cornerRadius *= s;
                } else {
                    c.rect = scaled(c.rect, transform);
                }
                if (c.clip) c.clip = scaled(*c.clip, transform);  // a scroll view's viewport, a wrapped label's frame
            },
            command);
    }
}

PointerEvent toUiUnits(PointerEvent event, const UiTransform& transform) {
    event.x = (event.x - transform.offsetX) / transform.scale;
    event.y = (event.y - transform.offsetY) / transform.scale;
    return event;
}

WheelEvent toUiUnits(WheelEvent event, const UiTransform& transform) {
    event.x = (event.x - transform.offsetX) / transform.scale;
    event.y = (event.y - transform.offsetY) / transform.scale;
    event.dx /= transform.scale;
    event.dy /= transform.scale;
    return event;
}

}  // namespace glint
