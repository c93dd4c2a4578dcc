#include "glass_veil.h"

#include <algorithm>

namespace glint {

VeilTones tintShades(float tintLuminance) {
    return {kDeepShade * tintLuminance, tintLuminance + kPaleShade * (1.0f - tintLuminance)};
}

GlassVeil adaptiveVeil(float reflected, float through, float throughput, float text, float target, VeilTones tones) {
    GlassVeil veil;
    veil.tone = text >= kMidLuminance ? 0.0f : 1.0f;
    const float glass = reflected + through;
    // Glass that is already legible stays as it is, whichever side of the text it lies (pale text over a backdrop
    // brighter than white).
    if ((std::max(glass, text) + 0.05f) / (std::min(glass, text) + 0.05f) >= target) return veil;
    // The glass luminance the text needs: at most this under light text, at least this under dark text.
    const float wanted = veil.tone == 0.0f ? (text + 0.05f) / target - 0.05f : target * (text + 0.05f) - 0.05f;
    // The glass under a full veil of the shade, or of black or white where the shade falls short of `wanted`.
    const float shade = veil.tone == 0.0f ? tones.dark : tones.light;
    const float shadeVeiled = reflected + throughput * shade;
    veil.shaded = shade != veil.tone && (veil.tone == 0.0f ? shadeVeiled <= wanted : shadeVeiled >= wanted);
    const float veiled = veil.shaded ? shadeVeiled : reflected + throughput * veil.tone;
    // How far the glass moves toward `wanted` per unit of veil; its sign is the tone's direction.
    const float span = veil.tone == 0.0f ? std::max(glass - veiled, 1e-6f) : std::min(glass - veiled, -1e-6f);
    veil.amount = std::clamp((glass - wanted) / span, 0.0f, 1.0f);
    return veil;
}

}  // namespace glint
