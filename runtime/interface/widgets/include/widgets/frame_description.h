#pragma once
// A frame as the UI describes it to the renderer, as Dear ImGui's ImDrawData is to its backends: the laid-out
// tree's draw list and every setting its pixels depend on. The UI fills it in (UiInternals::prepareFrame,
// runtime/interface/markup/include/markup/ui_internals.h), the renderer adds the lighting's part and draws it, reading nothing else of the UI.
// The renderer keeps one from frame to frame and fills it in place, so a frame reuses the last one's storage.
#include <glint/RenderBackend.h>
#include <glint/Ui.h>

#include "widgets/draw_list.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

// Everything beside the draw list that the frame's pixels depend on.
struct FrameSettings {
    PixelSize size;              // the framebuffer's size; the draw list is in its pixels
    // Framebuffer pixels per UI unit (Ui::transform): the renderer's own sizes in UI units (the blur behind frosted
    // glass, its thickness, the focus ring's band, the legibility backing's padding) are drawn this much larger.
    float scale = 1.0f;
    glm::vec3 background{0.0f};  // linear radiance behind every widget
    // Distance of the eye from the screen in framebuffer pixels; 0 picks 2.5 times the larger side of the frame.
    float viewerDistance = 0.0f;
    DisplayDeclaration display;
    // The frame budget's step (FrameBudget): the draw list already holds steps 1 and 3; the renderer draws step 2,
    // the coarser blur behind glass.
    GlassStep glassStep = GlassStep::Full;
    LightingDeclaration lighting;  // the post pass's exposure and tone mapping
    std::string sourcePath;        // relative pictures and models are found beside it
    // The lighting's part, which the renderer fills from the Lighting it draws with: the map set the frame is lit
    // by, and the rotation from the device's orientation when that set was captured.
    std::uint64_t mapGeneration = 0;
    glm::mat3 lookupRotation{1.0f};
    bool operator==(const FrameSettings&) const = default;
};

// Two equal descriptions are the same picture: the draw list carries every widget's look.
struct FrameDescription {
    std::vector<DrawCommand> commands;  // back to front
    FrameSettings settings;
    bool operator==(const FrameDescription&) const = default;
};

}  // namespace glint
