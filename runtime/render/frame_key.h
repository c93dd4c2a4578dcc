#pragma once
// What a frame's pixels depend on, and the parts of a frame drawn again when only its draw list changed
// (Renderer::renderIfChanged). Pure: no GL.
#include <glint/RenderBackend.h>
#include <glint/Ui.h>

#include "render/gl_target.h"
#include "widgets/draw_list.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// Everything the renderer adds to the draw list. A frame whose settings are unchanged can be drawn again only
// where its list changed.
struct FrameSettings {
    std::uint64_t mapGeneration = 0;
    glm::mat3 lookupRotation{1.0f};
    PixelSize size;
    glm::vec3 background{0.0f};
    float viewerDistance = 0.0f;
    DisplayDeclaration display;
    LightingDeclaration lighting;
    std::string sourcePath;  // relative pictures and models are found beside it
    std::vector<std::string> overlayLines;
    std::uint64_t overlayImageRevision = 0;
    unsigned framebuffer = 0;  // another one holds another frame
    bool operator==(const FrameSettings&) const = default;
};

// Two frames with equal keys are the same picture, so renderIfChanged can skip the second. The draw list
// carries every widget's look.
struct FrameKey {
    std::vector<DrawCommand> commands;
    FrameSettings settings;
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
