#include "glass_veil.h"

#include <algorithm>

namespace glint {

GlassVeil adaptiveVeil(float reflected, float through, float throughput, float text, float target) {
    GlassVeil veil;
    veil.tone = text >= kMidLuminance ? 0.0f : 1.0f;
    const float glass = reflected + through;
    // Glass that is already legible stays as it is, whichever side of the text it lies (pale text over a backdrop
    // brighter than white).
    if ((std::max(glass, text) + 0.05f) / (std::min(glass, text) + 0.05f) >= target) return veil;
    // The glass luminance the text needs: at most this under light text, at least this under dark text.
    const float wanted = veil.tone == 0.0f ? (text + 0.05f) / target - 0.05f : target * (text + 0.05f) - 0.05f;
    const float veiled = reflected + throughput * veil.tone;  // the glass under a full veil
    // How far the glass moves toward `wanted` per unit of veil; its sign is the tone's direction.
    const float span = veil.tone == 0.0f ? std::max(glass - veiled, 1e-6f) : std::min(glass - veiled, -1e-6f);
    veil.amount = std::clamp((glass - wanted) / span, 0.0f, 1.0f);
    return veil;
}

}  // namespace glint
