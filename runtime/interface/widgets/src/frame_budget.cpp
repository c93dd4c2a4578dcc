#include "widgets/frame_budget.h"

#include <array>
#include <cstdio>

namespace glint {

void FrameBudget::record(double frameSeconds, double budgetSeconds) {
    if (budgetSeconds <= 0.0) {
        *this = {};
        return;
    }
    if (frameSeconds > budgetSeconds) {
        under_ = 0;
        if (++over_ < kFramesOverBudget || step_ == GlassStep::OpaquePlates) return;
        step_ = static_cast<GlassStep>(static_cast<int>(step_) + 1);
        over_ = 0;
    } else if (frameSeconds < kStepUpShare * budgetSeconds) {
        over_ = 0;
        if (++under_ < kFramesUnderBudget || step_ == GlassStep::Full) return;
        step_ = static_cast<GlassStep>(static_cast<int>(step_) - 1);
        under_ = 0;
    } else {
        over_ = under_ = 0;
    }
}

std::string glassStepCaption(GlassStep step, double budgetSeconds) {
    static constexpr std::array<const char*, 4> kNames = {"full", "no dispersion", "lower blur resolution",
                                                          "opaque plates"};
    const int index = static_cast<int>(step);
    if (budgetSeconds <= 0.0) return std::string("glass: ") + kNames[static_cast<std::size_t>(index)] + " (no frame budget)";
    char line[96];
    std::snprintf(line, sizeof line, "glass: step %d of 3, %s (frame budget %.1f ms)", index,
                  kNames[static_cast<std::size_t>(index)], 1000.0 * budgetSeconds);
    return line;
}

void applyGlassStep(std::vector<DrawCommand>& commands, GlassStep step) {
    if (step == GlassStep::Full) return;
    if (step == GlassStep::OpaquePlates) {
        makeGlassOpaque(commands);
        return;
    }
    const auto withoutDispersion = [](LitSurface& surface) {
        if (surface.material.transmission > 0.0f) surface.material.dispersion = 0.0f;
    };
    for (DrawCommand& command : commands) {
        if (LitSurface* surface = std::get_if<LitSurface>(&command)) withoutDispersion(*surface);
        if (GlassGroupDraw* group = std::get_if<GlassGroupDraw>(&command)) {
            for (LitSurface& member : group->members) withoutDispersion(member);
        }
    }
}

}  // namespace glint
