#pragma once
// What a frame's pixels depend on, and the parts of a frame drawn again when only its draw list changed
// (Renderer::renderIfChanged). Pure: no GL.
#include <glint/RenderBackend.h>

#include "gl_target.h"
#include "widgets/frame_description.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// What the renderer draws over the UI's frame, and where.
struct RendererSettings {
    std::vector<std::string> overlayLines;
    std::uint64_t overlayImageRevision = 0;
    unsigned framebuffer = 0;  // another one holds another frame
    bool operator==(const RendererSettings&) const = default;
};

// Two frames with equal keys are the same picture, so renderIfChanged can skip the second. A frame whose
// settings are unchanged can be drawn again only where its list changed.
struct FrameKey {
    FrameDescription frame;
    RendererSettings renderer;
    bool operator==(const FrameKey&) const = default;
};

// The window pixels (y up) under UI rectangle `r` grown by `margin`, rounded outward and clipped to the frame.
gl::WindowRect toWindow(Rect r, float margin, PixelSize size);
gl::WindowRect intersect(const gl::WindowRect& a, const gl::WindowRect& b);
long areaOf(const std::vector<gl::WindowRect>& parts);

// The parts of frame `now` to draw again over frame `before` (changedRegions, in window pixels), when only the
// draw lists differ and the parts together are less than half the frame; none: draw all of it (something else
// changed, an overlay is shown, or the change is too large to be worth clipping). Each list comes with its
// redrawReaches; `overlayImage` says whether an overlay picture is drawn over the frame.
std::optional<std::vector<gl::WindowRect>> partsToRedraw(const FrameKey& before, const std::vector<Rect>& beforeReaches,
                                                         const FrameKey& now, const std::vector<Rect>& nowReaches,
                                                         bool overlayImage);

}  // namespace glint
