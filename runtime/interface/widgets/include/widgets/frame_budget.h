#pragma once
// <ui frame-budget>: when measured frames take longer than the budget, glass steps down a ladder of cheaper
// looks, and back up when frames fit again (docs/widgets.md, "Frame budget").
#include <glint/Ui.h>

#include "widgets/draw_list.h"

#include <string>
#include <vector>

namespace glint {

// The ladder's hysteresis: a step down after this many frames in a row over the budget, a step up after this many
// in a row under kStepUpShare of it. A frame between the two leaves the step and restarts both counts, so a frame
// rate that hovers at the budget does not flicker between two looks; each step is held at least kFramesOverBudget
// frames, long enough for the cheaper look to show in the times measured.
inline constexpr int kFramesOverBudget = 3;
inline constexpr int kFramesUnderBudget = 60;  // a second at 60 Hz
inline constexpr double kStepUpShare = 0.8;

// The ladder's state: the step glass is drawn at and the frames counted toward the next change.
class FrameBudget {
public:
    GlassStep step() const { return step_; }

    // One frame that took `frameSeconds`, against `budgetSeconds` (0 or less: no budget, the full look).
    void record(double frameSeconds, double budgetSeconds);

private:
    GlassStep step_ = GlassStep::Full;
    int over_ = 0, under_ = 0;
};

// The inspector's line for the ladder: "glass: step 2 of 3, lower blur resolution (frame budget 16.0 ms)", or
// "glass: full (no frame budget)".
std::string glassStepCaption(GlassStep step, double budgetSeconds);

// What steps 1 and 3 change in the draw list: no dispersion on any glass (glass groups' members too) from
// NoDispersion on, every glass the opaque plate of reduced transparency at OpaquePlates. Step 2
// (LowerBlurResolution) is the renderer's: it reads the step in the frame's settings.
void applyGlassStep(std::vector<DrawCommand>& commands, GlassStep step);

}  // namespace glint
