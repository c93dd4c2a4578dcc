#include "glass_captures.h"

#include "blur.h"
#include "command_bounds.h"
#include "frame_key.h"
#include "glass_group_field.h"
#include "rect_merge.h"

#include <algorithm>
#include <optional>

namespace glint {
namespace {

// The glass a command draws, as one surface: a glass surface, or a glass group's merged glass over its bounds.
std::optional<LitSurface> glassOf(const DrawCommand& command) {
    if (const LitSurface* surface = std::get_if<LitSurface>(&command); surface && surface->material.transmission > 0.0f) {
        return *surface;
    }
    if (const GlassGroupDraw* group = std::get_if<GlassGroupDraw>(&command)) {
        if (group->members.front().material.transmission > 0.0f) return glassGroupSurface(*group);
    }
    return std::nullopt;
}

bool overlap(const gl::WindowRect& a, const gl::WindowRect& b) {
    const gl::WindowRect both = intersect(a, b);
    return both.width > 0 && both.height > 0;
}

}  // namespace

float glassSigmaPixels(const Material& material, float scale) { return material.frost * kFrostBlurPixels * scale; }

GlassCaptures planGlassCaptures(const std::vector<DrawCommand>& commands, const std::vector<Rect>& reaches,
                                const std::vector<bool>& drawnInPlace, float scale, PixelSize size,
                                bool coarserBlur) {
    GlassCaptures plan;
    plan.blurOf.assign(commands.size(), -1);
    std::vector<gl::WindowRect> writtenSinceCapture;  // what the commands since the latest capture wrote
    for (std::size_t i = 0; i < commands.size(); ++i) {
        if (!drawnInPlace[i]) continue;
        if (const std::optional<LitSurface> glassSurface = glassOf(commands[i])) {
            const LitSurface& glass = *glassSurface;
            const gl::WindowRect reads = toWindow(glass.rect, glassReadMargin(glass.material, scale), size);
            const bool touched = std::any_of(writtenSinceCapture.begin(), writtenSinceCapture.end(),
                                             [&](const gl::WindowRect& written) { return overlap(written, reads); });
            if (plan.captures.empty() || touched) {
                plan.captures.push_back({.before = i, .blurs = {}});
                writtenSinceCapture.clear();
            }
            std::vector<GlassCaptures::Blur>& blurs = plan.captures.back().blurs;
            const float sigma = glassSigmaPixels(glass.material, scale);
            auto blur = std::find_if(blurs.begin(), blurs.end(),
                                     [sigma](const GlassCaptures::Blur& b) { return b.sigmaPixels == sigma; });
            if (blur == blurs.end()) {
                blur = blurs.insert(blurs.end(), {.sigmaPixels = sigma,
                                                  .reduction = gl::BackdropBlur::reductionFor(sigma, coarserBlur),
                                                  .regions = {}});
            }
            blur->regions.push_back(reads);
            plan.blurOf[i] = static_cast<int>(blur - blurs.begin());
            // Glass writes its rectangle and antialiased edge, not all it reads.
            constexpr float kEdge = 2.0f;
            const Rect shape{glass.rect.x - kEdge, glass.rect.y - kEdge, glass.rect.width + 2.0f * kEdge,
                             glass.rect.height + 2.0f * kEdge};
            writtenSinceCapture.push_back(toWindow(writtenPart(commands[i], shape), 0.0f, size));
        } else {
            writtenSinceCapture.push_back(toWindow(writtenPart(commands[i], reaches[i]), 0.0f, size));
        }
    }
    // Regions that overlap become one, so that no pixel is blurred twice and no pass overwrites another's result.
    for (GlassCaptures::Capture& capture : plan.captures) {
        for (GlassCaptures::Blur& blur : capture.blurs) mergeNearRects(blur.regions, 0);
    }
    return plan;
}

}  // namespace glint
