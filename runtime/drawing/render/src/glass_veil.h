#pragma once
// The veil of adaptive glass (variant="regular" or "tinted") in C++, the maths of shaders/glass_veil.glsl line for
// line: tests/render/glass_veil_test.cpp pins it to a search for the least veil, and the shader to it.
//
// Glass as drawn in its flat middle is the room's reflection plus what passes through it, R + k * T (k = (1 - F) *
// transmission, T what is behind, blurred and tinted). The veil mixes T toward a tone, black under light text and
// white under dark text, by an amount a: R + k * ((1 - a) * T + a * tone). Luminance is linear in the colour, so the
// glass's luminance moves linearly with a, and the least a that brings it to WCAG 2's contrast with the text is a
// ratio. Text at or above kMidLuminance (the luminance whose contrast against black and white is the same) gets the
// dark tone, which reaches 4.5:1 for it where the white one cannot, and darker text the white tone.
//
// Tinted glass veils toward shades of its own tint instead, so that a blue tile over a light backdrop deepens to a
// darker blue rather than to slate: its dark tone is the tint scaled by kDeepShade, its light tone the tint mixed
// toward white by kPaleShade (same hue). Where a full veil of the shade cannot reach the target (a pale tint under
// white text), the veil takes black or white after all, so that the text keeps its contrast.

#include <glint/Color.h>

namespace glint {

// The contrast the veil aims at: WCAG 2 AA's 4.5:1 for body text, with room for the frame's 8-bit rounding and for
// the Fresnel term, which takes a little more of the light away from the middle's edges than from its centre, where
// the veil measures it (GlassVeil.RegularGlassDrawsTheLeastVeilThatBringsItsTextTo4p5 draws 4.48:1 aiming at 4.5).
inline constexpr float kGlassContrast = 4.6f;

// The tinted variant's shades (shaders/glass_veil.glsl): dark = tint * kDeepShade, light = mix(tint, 1, kPaleShade).
inline constexpr float kDeepShade = 0.5f;
inline constexpr float kPaleShade = 0.5f;

// The luminances of the tones a veil may take: black and white for regular glass, the tint's shades for tinted.
struct VeilTones {
    float dark = 0.0f;
    float light = 1.0f;
};
VeilTones tintShades(float tintLuminance);

struct GlassVeil {
    float tone = 0.0f;    // 0 black, 1 white
    float amount = 0.0f;  // 0 none ... 1 the glass's transmitted light replaced by the tone
    bool shaded = false;  // the tone is the tint's shade (VeilTones) rather than black or white
};

// The least veil that brings glass of luminance `reflected` + `through` (its reflection and what passes through it,
// in luminance) to `target` against text of luminance `text`; `throughput` is k, the part of the tone's own light
// that reaches the eye. Where even a full veil falls short (a room reflected brighter than the target allows), the
// amount is 1. `tones` are the luminances of the tones, the tint's shades where they can reach the target.
GlassVeil adaptiveVeil(float reflected, float through, float throughput, float text, float target,
                       VeilTones tones = {});

}  // namespace glint
