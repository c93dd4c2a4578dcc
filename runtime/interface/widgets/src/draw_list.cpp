#include "widgets/draw_list.h"

#include "custom_widget_draw.h"
#include "widgets/pages.h"
#include "widgets/scrolling.h"
#include "widgets/text_field.h"
#include "widgets/text_measurer.h"
#include "text/text_boundaries.h"

#include <glint/Color.h>

#include <algorithm>
#include <type_traits>

namespace glint {
namespace {

constexpr glm::vec3 kAccentLinear{0.07f, 0.45f, 0.12f};  // the "on" colour of toggles and slider fills

// A lifted surface is nearer the light: it gives off a little more, as Material's elevation overlay lightens a
// raised surface, so that a lift reads where its shadow cannot (dark on a dark background). Linear radiance per
// pixel of lift: 6 pixels add 0.06, about a 7% lighter face on a dark chrome button.
constexpr float kLiftLightPerPixel = 0.01f;

glm::vec3 emissionOf(const Widget& widget) {
    return srgbToLinear(glm::vec3(widget.emission)) * widget.emissionStrength * widget.emission.a +
           glm::vec3(kLiftLightPerPixel * widget.lift);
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
    Material trackMaterial = w.surfaceMaterial();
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
    // Half the knob: a bar a designer sees grow with the slider's height (0.3 of it read as a hairline at 28).
    const float trackHeight = std::max(6.0f, 0.5f * frame.height);
    const Rect track{frame.x + 0.5f * thumb, frame.y + 0.5f * (frame.height - trackHeight),
                     std::max(frame.width - thumb, 0.0f), trackHeight};
    Shape trackShape = w.shape;
    trackShape.cornerRadius = 0.5f * trackHeight;
    // A flat face with rounded edges, not a rod whose bevel leaves one bright line along the middle.
    trackShape.bevelWidth = 0.3f * trackHeight;
    out.push_back(LitSurface{track, trackShape, w.surfaceMaterial(), opacity});
    const Rect filled{track.x, track.y, track.width * fraction, track.height};
    if (filled.width > 1.0f) {
        out.push_back(LitSurface{filled, trackShape, tinted(*builtinMaterial("plastic"), kAccentLinear / 0.45f), opacity});
    }
    out.push_back(knob({track.x + track.width * fraction - 0.5f * thumb, frame.y, thumb, thumb}, opacity));
}

// A scroll bar: a pill of chrome along the viewport's right (or bottom) edge whose thumb is to its track as the
// viewport is to the content, placed as the offset is in the range, and shortened by an overscroll.
constexpr float kScrollBarThickness = 6.0f;
constexpr float kScrollBarInset = 3.0f;
constexpr float kScrollBarShortestThumb = 24.0f;

void addScrollBar(const ScrollAxis& axis, Rect frame, bool vertical, float opacity, std::vector<DrawCommand>& out) {
    if (axis.range <= 0.0f || axis.viewport <= 0.0f || opacity <= 0.0f) return;
    const float track = (vertical ? frame.height : frame.width) - 2.0f * kScrollBarInset;
    const float content = axis.range + axis.viewport;
    const float natural = std::max(track * axis.viewport / content, std::min(kScrollBarShortestThumb, track));
    const float thumb = std::max(natural - std::abs(axis.overscroll()), kScrollBarThickness);
    const float along = kScrollBarInset + std::max(track - thumb, 0.0f) * axis.offset() / axis.range;
    const Rect rect = vertical ? Rect{frame.x + frame.width - kScrollBarInset - kScrollBarThickness, frame.y + along,
                                      kScrollBarThickness, thumb}
                               : Rect{frame.x + along, frame.y + frame.height - kScrollBarInset - kScrollBarThickness,
                                      thumb, kScrollBarThickness};
    Shape shape;
    shape.cornerRadius = 0.5f * kScrollBarThickness;
    shape.bevelWidth = 0.5f * kScrollBarThickness;
    shape.curvature = 0.0f;
    out.push_back(LitSurface{rect, shape, *builtinMaterial("chrome"), opacity});
}

// A scroll view leaves out the children that lie wholly farther than this outside its frame: nothing a widget draws
// reaches farther past the frames of it and its descendants than a 64-pixel lift's shadow (161 pixels) and a
// glyph's overhang, so what is left out would be clipped away whole. (A label whose text runs more than 95 pixels
// past its frame is the one thing that could show and does not, while its frame is out of view.)
constexpr float kScrolledOutMargin = 256.0f;

// The rectangle around a widget's frame and all its visible descendants'.
Rect subtreeBounds(const Widget& w) {
    Rect bounds = w.frame;
    for (const auto& child : w.children) {
        if (!child->visible) continue;
        const Rect inner = subtreeBounds(*child);
        const float x0 = std::min(bounds.x, inner.x), y0 = std::min(bounds.y, inner.y);
        const float x1 = std::max(bounds.x + bounds.width, inner.x + inner.width);
        const float y1 = std::max(bounds.y + bounds.height, inner.y + inner.height);
        bounds = {x0, y0, x1 - x0, y1 - y0};
    }
    return bounds;
}

bool scrolledOut(const Widget& child, Rect viewport) {
    if (!child.visible) return false;
    const Rect b = subtreeBounds(child);
    const Rect reach{b.x - kScrolledOutMargin, b.y - kScrolledOutMargin, b.width + 2.0f * kScrolledOutMargin,
                     b.height + 2.0f * kScrolledOutMargin};
    const Rect met = intersection(reach, viewport);
    return met.width <= 0.0f || met.height <= 0.0f;
}

// The colour of the first text drawn on `w`'s own surface: its caption, else the first of its descendants' texts
// that lies on no surface of their own (a button inside a glass panel carries its caption on its face). The alpha
// is left aside, so that a text faded out, or hidden by glint lint --contrast while it measures, keeps the glass
// as it is when the text shows.
std::optional<glm::vec3> textOnSurface(const Widget& w, bool own = true) {
    if (!w.visible) return std::nullopt;
    if (!own && (w.drawsSurface || w.kind == WidgetKind::Button || w.kind == WidgetKind::TextField)) return std::nullopt;
    const bool textKind = w.kind == WidgetKind::Label || w.kind == WidgetKind::Button || w.kind == WidgetKind::TextField;
    if (textKind && !w.text.empty() && w.relief == TextRelief::None) return srgbToLinear(glm::vec3(w.textColor));
    for (const auto& child : w.children) {
        if (auto found = textOnSurface(*child, false)) return found;
    }
    return std::nullopt;
}

// The tinted variant's layer covers half of what passes through; with no tint it is the accent colour.
constexpr float kTintedGlassLayer = 0.5f;

GlassAdaptation glassAdaptationOf(const Widget& w, const Material& drawn) {
    GlassAdaptation adaptation;
    if (drawn.transmission <= 0.0f) return adaptation;
    if (w.glassVariant == GlassVariant::Tinted) {
        adaptation.tintColor = w.tint.value_or(kAccentLinear / 0.45f);
        adaptation.tintAmount = kTintedGlassLayer;
    }
    adaptation.legibleText = textOnSurface(w);
    adaptation.veilsForText = w.glassVariant == GlassVariant::Regular || w.glassVariant == GlassVariant::Tinted;
    return adaptation;
}

// A label's or caption's text, engraved into or embossed out of `beneath` when it asks for relief and the surface is
// opaque (glass has no material for letters to be cut into, so they stay flat there). Wrapped lines are clipped to
// the widget's frame: those a fixed height leaves no room for are cut there, not drawn over what lies below.
TextRun textOf(const Widget& w, float opacity, const LitSurface* beneath) {
    const ParagraphStyle style = paragraphStyle(w);
    TextRun run{w.frame, w.text, w.fontSize, w.textColor, alongDirection(w.textAlignment, isRightToLeftParagraph(w.text)),
                opacity};
    run.weight = style.weight;
    run.maxLines = style.maxLines;
    run.lineHeight = style.lineHeight;
    run.legibilityGuard = w.legibilityGuard;
    if (run.maxLines != 1) run.clip = w.frame;
    if (w.relief != TextRelief::None && w.reliefDepth > 0.0f && beneath && beneath->material.transmission <= 0.0f) {
        run.relief = TextReliefDraw{w.relief, w.reliefDepth, *beneath};
        run.relief->surface.opacity = opacity;  // the letters fade with the label
    }
    return run;
}

// Moves, scales and fades the commands a page of a changing <pages> drew (from `first` on) to where the
// transition shows it, and clips them to the pages' frame so that neither page draws outside it.
void placePage(const Widget& pages, bool leaving, std::vector<DrawCommand>& out, std::size_t first) {
    const PagePlacement place = pagePlacement(pages, leaving);
    const float cx = pages.frame.x + 0.5f * pages.frame.width, cy = pages.frame.y + 0.5f * pages.frame.height;
    const auto moved = [&](Rect r) {
        return Rect{cx + (r.x - cx) * place.scale + place.dx, cy + (r.y - cy) * place.scale + place.dy,
                    r.width * place.scale, r.height * place.scale};
    };
    const auto scaled = [&](Shape shape) {
        shape.cornerRadius *= place.scale;
        shape.bevelWidth *= place.scale;
        return shape;
    };
    for (std::size_t i = first; i < out.size(); ++i) {
        std::visit(
            [&](auto& c) {
                using Command = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<Command, GlassGroupDraw>) {
                    for (LitSurface& member : c.members) {
                        member.rect = moved(member.rect);
                        member.shape = scaled(member.shape);
                        member.opacity *= place.opacity;
                    }
                    c.spacing *= place.scale;
                } else if constexpr (std::is_same_v<Command, TextRun>) {
                    c.box = moved(c.box);
                    c.fontSize *= place.scale;
                    if (place.scale != 1.0f) {
                        // Letters at the scaled size can measure a little wider than the scaled box (advances
                        // round to pixels), which would cut them short; the box grows on the side its alignment
                        // leaves free.
                        const float slack = 0.05f * c.box.width + 2.0f;
                        c.box.width += slack;
                        if (c.alignment == Alignment::Center) c.box.x -= 0.5f * slack;
                        if (c.alignment == Alignment::End) c.box.x -= slack;
                    }
                    if (c.relief) {
                        c.relief->depth *= place.scale;
                        c.relief->surface.rect = moved(c.relief->surface.rect);
                        c.relief->surface.shape = scaled(c.relief->surface.shape);
                        c.relief->surface.opacity *= place.opacity;
                    }
                } else if constexpr (!std::is_same_v<Command, GlassGroupDraw>) {
                    c.rect = moved(c.rect);
                }
                if constexpr (std::is_same_v<Command, LitSurface>) c.shape = scaled(c.shape);
                if constexpr (std::is_same_v<Command, LiftShadow>) {
                    c.cornerRadius *= place.scale;
                    c.lift *= place.scale;
                }
                if constexpr (std::is_same_v<Command, FocusRing> || std::is_same_v<Command, FlatFill>) {
                    c.cornerRadius *= place.scale;
                }
                if constexpr (!std::is_same_v<Command, GlassGroupDraw>) c.opacity *= place.opacity;
                if (c.clip) c.clip = moved(*c.clip);
            },
            out[i]);
        clipTo(out[i], pages.frame);
    }
}

// A <glass-group>'s children drew their commands from `first` on: their glass surfaces (those not clipped by a
// scroll view inside the group, which draw within it alone) become one GlassGroupDraw where the first of them was,
// and everything else (captions, icons, opaque widgets) keeps its place, so it lies over the merged glass as over
// each glass before. A lone glass stays as it is.
void mergeGroupGlass(const Widget& group, std::size_t first, std::vector<DrawCommand>& out) {
    GlassGroupDraw merged{{}, group.spacing};
    std::size_t slot = out.size();
    std::size_t kept = first;
    for (std::size_t i = first; i < out.size(); ++i) {
        const LitSurface* surface = std::get_if<LitSurface>(&out[i]);
        if (surface && surface->material.transmission > 0.0f && !surface->clip) {
            if (merged.members.empty()) slot = kept;
            merged.members.push_back(*surface);
            continue;
        }
        if (kept != i) out[kept] = std::move(out[i]);
        ++kept;
    }
    if (merged.members.size() < 2) {
        // Nothing to merge: put the commands back as they were drawn.
        if (merged.members.size() == 1) {
            out.resize(kept);
            out.insert(out.begin() + static_cast<std::ptrdiff_t>(slot), merged.members.front());
        }
        return;
    }
    out.resize(kept);
    out.insert(out.begin() + static_cast<std::ptrdiff_t>(slot), std::move(merged));
}

// `beneath` is the lit surface the nearest enclosing widget drew, which relief text is cut into.
void collect(const UiTree& tree, const Widget& w, float inheritedOpacity, const LitSurface* beneath,
             std::vector<DrawCommand>& out) {
    if (!w.visible) return;
    const float opacity = inheritedOpacity * w.opacity;
    if (opacity <= 0.0f) return;
    std::optional<LitSurface> surface;  // what this widget draws that its text and children lie on
    const auto addSurface = [&] {
        surface = LitSurface{w.frame, w.shape, w.surfaceMaterial(), opacity, emissionOf(w)};
        surface->glass = glassAdaptationOf(w, surface->material);
        out.push_back(*surface);
        beneath = &*surface;
    };
    if (w.background.a > 0.0f) {
        out.push_back(FlatFill{w.frame, std::min(w.shape.cornerRadius, 0.5f * std::min(w.frame.width, w.frame.height)),
                               w.background, opacity});
    }
    if (w.lift > 0.0f && (w.drawsSurface || w.customType)) out.push_back(LiftShadow{w.frame, w.shape.cornerRadius, w.lift, opacity});
    switch (w.kind) {
        case WidgetKind::Toggle: addToggle(w, opacity, out); break;
        case WidgetKind::Slider: addSlider(w, opacity, out); break;
        case WidgetKind::Label:
            if (!w.text.empty()) out.push_back(textOf(w, opacity, beneath));
            break;
        case WidgetKind::Image:
            // The backplate a material asks for lies behind the picture, and stays when there is none.
            if (w.drawsSurface) addSurface();
            if (!w.source.empty()) out.push_back(ImageQuad{w.frame, w.source, opacity, w.sourcePlace});
            break;
        case WidgetKind::Model:
            out.push_back(ModelDraw{w.frame, w.source, w.surfaceMaterial(), w.yawDegrees, w.pitchDegrees, opacity});
            break;
        case WidgetKind::Custom: addCustomWidget(tree, w, opacity, out); break;
        case WidgetKind::TextField: addTextField(tree, w, opacity, out); break;
        case WidgetKind::Button:
            addSurface();
            if (!w.text.empty()) out.push_back(textOf(w, opacity, beneath));
            break;
        default:
            if (w.drawsSurface) addSurface();
            break;
    }
    if (&w == tree.input.focused && tree.input.focusVisible) {
        const float radius = w.kind == WidgetKind::Toggle || w.kind == WidgetKind::Slider ? 0.5f * w.frame.height
                                                                                         : w.shape.cornerRadius;
        out.push_back(customFocusRing(tree, w, opacity).value_or(FocusRing{w.frame, radius, opacity}));
    }
    const std::size_t content = out.size();
    for (const auto& child : w.children) {
        if (isScrollView(w) && scrolledOut(*child, w.frame)) continue;
        const bool leaving = isLeavingPage(w, *child);
        if (isHiddenPage(w, *child) && !leaving) continue;
        const std::size_t first = out.size();
        collect(tree, *child, opacity, beneath, out);
        if (leavingPage(w)) placePage(w, leaving, out, first);
    }
    if (w.kind == WidgetKind::GlassGroup) mergeGroupGlass(w, content, out);
    if (isScrollView(w)) {
        const float bar = opacity * w.scroll.barOpacity();
        if (w.scroll.scrollsY()) addScrollBar(w.scroll.y, w.frame, true, bar, out);
        if (w.scroll.scrollsX()) addScrollBar(w.scroll.x, w.frame, false, bar, out);
        for (std::size_t i = content; i < out.size(); ++i) clipTo(out[i], w.frame);
    }
}

}  // namespace

Alignment alongDirection(Alignment alignment, bool rightToLeft) {
    if (!rightToLeft || alignment == Alignment::Center) return alignment;
    return alignment == Alignment::Start ? Alignment::End : Alignment::Start;
}

Rect intersection(Rect a, Rect b) {
    const float x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const float x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
    return {x0, y0, std::max(x1 - x0, 0.0f), std::max(y1 - y0, 0.0f)};
}

const std::optional<Rect>& clipOf(const DrawCommand& command) {
    return std::visit([](const auto& c) -> const std::optional<Rect>& { return c.clip; }, command);
}

void clipTo(DrawCommand& command, Rect viewport) {
    std::visit([viewport](auto& c) { c.clip = c.clip ? intersection(*c.clip, viewport) : viewport; }, command);
}

Rect glassGroupBounds(const GlassGroupDraw& group) {
    if (group.members.empty()) return {};
    float x0 = group.members[0].rect.x, y0 = group.members[0].rect.y, x1 = x0, y1 = y0;
    for (const LitSurface& member : group.members) {
        x0 = std::min(x0, member.rect.x), y0 = std::min(y0, member.rect.y);
        x1 = std::max(x1, member.rect.x + member.rect.width), y1 = std::max(y1, member.rect.y + member.rect.height);
    }
    const float grow = std::max(group.spacing, 0.0f);
    return {x0 - grow, y0 - grow, x1 - x0 + 2.0f * grow, y1 - y0 + 2.0f * grow};
}

void makeGlassOpaque(std::vector<DrawCommand>& commands) {
    const auto makeOpaque = [](LitSurface& surface) {
        if (surface.material.transmission <= 0.0f) return;
        const GlassAdaptation& variant = surface.glass;
        surface.material = opaquePlate(surface.material, variant.legibleText,
                                       variant.tintAmount > 0.0f ? std::optional(variant.tintColor) : std::nullopt);
        surface.glass = {};  // an opaque plate has nothing to veil
    };
    for (DrawCommand& command : commands) {
        if (LitSurface* surface = std::get_if<LitSurface>(&command)) makeOpaque(*surface);
        if (GlassGroupDraw* group = std::get_if<GlassGroupDraw>(&command)) {
            for (LitSurface& member : group->members) makeOpaque(member);
        }
    }
}

void collectDrawList(const UiTree& tree, std::vector<DrawCommand>& commands) {
    commands.clear();
    collect(tree, tree.root, 1.0f, nullptr, commands);
}

}  // namespace glint
