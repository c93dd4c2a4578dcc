#pragma once
// glint lint --contrast: text whose colour is too close to what is drawn behind it for WCAG 2's 4.5:1, found as the
// legibility guard finds it (shaders/legibility.glsl) in a headless frame of the UI, and what the guard will do.
#include "snapshot/snapshot.h"

#include <glm/vec3.hpp>

#include <vector>

namespace glint {

inline constexpr double kLegibleContrast = 4.5;  // WCAG 2 AA for body text

// What the guard does to text of a colour over a backdrop of a luminance, as legibility.glsl decides it: below the
// target the text's tone moves (toward white when it is the lighter, toward black when the darker) where that alone
// reaches it; else the colour stays and a backing (a shadow behind light text, a pale glow behind dark) goes beneath
// the glyphs at the opacity that reaches it.
struct LegibilityDecision {
    double contrast = 0.0;        // the text's against the backdrop, as it is
    bool toned = false;
    glm::vec3 tonedColor{0.0f};   // linear: the colour the tone moves to, when toned
    bool darkBacking = false;     // the backing is a shadow (else a pale glow)
    double backingAlpha = 0.0;    // its opacity beside the strokes; 0 when none is needed
};
LegibilityDecision decideLegibility(glm::vec3 textLinear, double backdropLuminance, double target = kLegibleContrast);

// A warning at the element of each text of the scene's UI (a label, a button's caption, a text field's text) whose
// colour has under 4.5:1 against the mean relative luminance of what the frame draws behind the text, with the
// guard's remedy. The frame is drawn once with every text transparent; the scene's texts are put back after.
std::vector<Diagnostic> checkContrast(HeadlessScene& scene);

}  // namespace glint
