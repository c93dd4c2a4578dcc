#pragma once
// Which glass of a scene pass shares which capture of the backdrop: one capture, taken before the first glass,
// serves every later glass whose reads nothing drawn since has touched (docs/architecture.md, "Glass").
#include "gl_target.h"
#include "widgets/draw_list.h"

#include <cstddef>
#include <vector>

namespace glint {

struct GlassCaptures {
    // One blur of a capture: every glass of that sigma reads it, inside the merged regions their reads cover.
    struct Blur {
        float sigmaPixels = 0.0f;
        int reduction = 1;  // BackdropBlur::reductionFor; 1: clear glass reads a copy
        std::vector<gl::WindowRect> regions;
    };
    struct Capture {
        std::size_t before = 0;   // the command it is taken before: the first glass that reads it
        std::vector<Blur> blurs;  // one per sigma its glass blurs with
    };
    std::vector<Capture> captures;
    // Per command: the blur of the latest capture (taken before it) that the command, a glass, reads; -1 for a
    // command that is no glass drawn in place.
    std::vector<int> blurOf;
};

// The blur behind glass, in framebuffer pixels (FrameSettings::scale grows it as it grows the UI).
float glassSigmaPixels(const Material& material, float scale);

// Plans the captures of one scene pass over `commands` with their redrawReaches: `drawnInPlace` says which
// commands the pass draws where they stand in the list (not deferred text, not culled). A glass joins the latest
// capture when no command drawn in place between that capture and the glass writes into what the glass reads (its
// rectangle grown by glassReadMargin); otherwise a new capture is taken before it. So glass beside glass, farther
// apart than the reads, shares one capture, and glass over (or within the blur of) glass drawn before it sees
// that glass, from a capture taken after it.
// `coarserBlur` is the frame budget's LowerBlurResolution step.
GlassCaptures planGlassCaptures(const std::vector<DrawCommand>& commands, const std::vector<Rect>& reaches,
                                const std::vector<bool>& drawnInPlace, float scale, PixelSize size,
                                bool coarserBlur = false);

}  // namespace glint
