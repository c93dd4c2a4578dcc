#include "command_bounds.h"

#include "rect_merge.h"

#include <algorithm>
#include <variant>

namespace glint {
namespace {

Rect redrawReach(const DrawCommand& command, const TextReach& textReach, float scale) {
    if (const TextRun* text = std::get_if<TextRun>(&command)) return textReach(*text);
    const Rect bounds = boundsOf(command, scale);
    constexpr float kEdge = 2.0f;  // antialiased edges
    return {bounds.x - kEdge, bounds.y - kEdge, bounds.width + 2.0f * kEdge, bounds.height + 2.0f * kEdge};
}

// Commands whose pixels depend on what the frame holds beneath them when they are drawn: glass blurs and refracts
// it, and guarded text measures its contrast against it.
bool readsTheScene(const DrawCommand& command, bool legibilityGuard) {
    if (const LitSurface* surface = std::get_if<LitSurface>(&command)) return surface->material.transmission > 0.0f;
    if (const GlassGroupDraw* group = std::get_if<GlassGroupDraw>(&command)) {
        return group->members.front().material.transmission > 0.0f;
    }
    if (const TextRun* text = std::get_if<TextRun>(&command)) return isGuarded(*text, legibilityGuard);
    return false;
}

}  // namespace

float glassReadMargin(const Material& material, float scale) {
    const float refraction = material.thickness > 0.0f ? 2.0f * material.thickness : kGlassThicknessPixels;
    return (3.0f * material.frost * kFrostBlurPixels + refraction) * scale + 2.0f;
}

Rect unite(Rect a, Rect b) {
    const float x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const float x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

bool overlaps(Rect a, Rect b) {
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

Rect boundsOf(const DrawCommand& command, float scale) {
    return std::visit(
        [scale](const auto& c) -> Rect {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, TextRun>) return c.box;
            else if constexpr (std::is_same_v<T, LiftShadow>) {
                const float grow = 1.5f * c.lift + 1.0f;
                return {c.rect.x - grow, c.rect.y - grow, c.rect.width + 2 * grow, c.rect.height + 2 * grow + c.lift};
            } else if constexpr (std::is_same_v<T, FocusRing>) {
                const float margin = kFocusRingMargin * scale;
                return {c.rect.x - margin, c.rect.y - margin, c.rect.width + 2 * margin, c.rect.height + 2 * margin};
            } else if constexpr (std::is_same_v<T, LitSurface>) {
                // Glass reads what is around it for its blur and refraction.
                const float grow = c.material.transmission > 0.0f ? glassReadMargin(c.material, scale) : 0.0f;
                return {c.rect.x - grow, c.rect.y - grow, c.rect.width + 2 * grow, c.rect.height + 2 * grow};
            } else if constexpr (std::is_same_v<T, GlassGroupDraw>) {
                const Material& material = c.members.front().material;
                const Rect r = glassGroupBounds(c);
                const float grow = material.transmission > 0.0f ? glassReadMargin(material, scale) : 0.0f;
                return {r.x - grow, r.y - grow, r.width + 2 * grow, r.height + 2 * grow};
            } else {
                return c.rect;
            }
        },
        command);
}

bool contains(Rect outer, Rect inner) {
    return inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width &&
           inner.y + inner.height <= outer.y + outer.height;
}

std::vector<Rect> redrawReaches(const std::vector<DrawCommand>& commands, const TextReach& textReach, float scale) {
    std::vector<Rect> reaches;
    reaches.reserve(commands.size());
    for (const DrawCommand& command : commands) reaches.push_back(redrawReach(command, textReach, scale));
    return reaches;
}

Rect writtenPart(const DrawCommand& command, Rect reach) {
    const std::optional<Rect>& clip = clipOf(command);
    return clip ? intersection(reach, *clip) : reach;
}

std::vector<bool> deferrableText(const std::vector<DrawCommand>& commands, const std::vector<Rect>& reaches) {
    std::vector<bool> deferred(commands.size(), false);
    std::vector<Rect> drawnLater;  // what the commands after i that are drawn in place may write
    for (std::size_t i = commands.size(); i-- > 0;) {
        const Rect bounds = reaches[i];
        if (std::holds_alternative<TextRun>(commands[i])) {
            deferred[i] = std::none_of(drawnLater.begin(), drawnLater.end(),
                                       [&](const Rect& later) { return overlaps(bounds, later); });
        }
        if (!deferred[i]) drawnLater.push_back(writtenPart(commands[i], bounds));
    }
    return deferred;
}

std::optional<std::vector<Rect>> changedRegions(const std::vector<DrawCommand>& before,
                                                const std::vector<Rect>& beforeReaches,
                                                const std::vector<DrawCommand>& now,
                                                const std::vector<Rect>& nowReaches, bool legibilityGuard) {
    // Focus rings pair up apart from the rest: Tab moves the focus, a pointer press hides the ring, and a ring that
    // comes or goes is a change where it is, not a list of another length. Where the rings differ at all (in number, look or
    // place in the order), every ring of both lists is a part.
    // Indices of the focus rings of a list, and of the rest.
    const auto split = [](const std::vector<DrawCommand>& list, std::vector<std::size_t>& rings) {
        std::vector<std::size_t> rest;
        for (std::size_t i = 0; i < list.size(); ++i) (std::holds_alternative<FocusRing>(list[i]) ? rings : rest).push_back(i);
        return rest;
    };
    std::vector<std::size_t> ringsBefore, ringsNow;
    const std::vector<std::size_t> restBefore = split(before, ringsBefore), restNow = split(now, ringsNow);
    std::vector<Rect> parts;
    bool changed = false;
    // A changed command is a part where it writes; one wholly clipped away (scrolled out of view) is none.
    const auto addPart = [&](const std::vector<DrawCommand>& list, const std::vector<Rect>& reaches, std::size_t i) {
        changed = true;
        const Rect written = writtenPart(list[i], reaches[i]);
        if (written.width > 0.0f && written.height > 0.0f) parts.push_back(written);
    };
    if (restBefore.size() == restNow.size()) {
        // Command by command: a change is where the command was and is.
        for (std::size_t i = 0; i < restNow.size(); ++i) {
            if (before[restBefore[i]] == now[restNow[i]]) continue;
            addPart(before, beforeReaches, restBefore[i]);
            addPart(now, nowReaches, restNow[i]);
        }
    } else {
        // A widget came or went: past the commands both lists begin with and end with, every command of either
        // list is a part. A pixel outside them is drawn by the same commands in the same order in both frames.
        const auto same = [&](std::size_t b, std::size_t n) { return before[restBefore[b]] == now[restNow[n]]; };
        std::size_t head = 0, tail = 0;
        while (head < restBefore.size() && head < restNow.size() && same(head, head)) ++head;
        while (tail < restBefore.size() - head && tail < restNow.size() - head &&
               same(restBefore.size() - 1 - tail, restNow.size() - 1 - tail)) {
            ++tail;
        }
        for (std::size_t i = head; i + tail < restBefore.size(); ++i) addPart(before, beforeReaches, restBefore[i]);
        for (std::size_t i = head; i + tail < restNow.size(); ++i) addPart(now, nowReaches, restNow[i]);
    }
    const bool ringsChanged = ringsBefore != ringsNow ||
                              !std::all_of(ringsNow.begin(), ringsNow.end(), [&](std::size_t i) { return before[i] == now[i]; });
    if (ringsChanged) {
        for (const std::size_t i : ringsBefore) addPart(before, beforeReaches, i);
        for (const std::size_t i : ringsNow) addPart(now, nowReaches, i);
    }
    if (!changed) return std::nullopt;
    // Until nothing moves: a part takes in the whole reach of each command that reads the scene and touches it
    // (its clip aside: glass near a scroll view's edge reads what lies beyond it), and parts within a pixel of each
    // other become one (their window rectangles are rounded outward).
    for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t i = 0; i < now.size(); ++i) {
            if (!readsTheScene(now[i], legibilityGuard)) continue;
            const Rect reach = nowReaches[i];
            const Rect written = writtenPart(now[i], reach);
            if (written.width <= 0.0f || written.height <= 0.0f) continue;  // it reads for nothing it shows
            for (Rect& part : parts) {
                if (!overlaps(reach, part) || contains(part, reach)) continue;
                // Grown only when the union is another rectangle: a part's right edge is x + width in floats, which
                // can round to just short of the reach's though the union took the reach's edge, and a test of
                // containment alone would then grow it again without end.
                const Rect united = unite(part, reach);
                if (united == part) continue;
                part = united;
                grew = true;
            }
        }
        if (mergeNearRects(parts, 1.0f)) grew = true;
    }
    return parts;
}

}  // namespace glint
