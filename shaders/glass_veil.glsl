// The veil of adaptive glass: the least mix of what passes through the glass toward black (under light text) or
// white (under dark text) that brings the glass to the target contrast with the text it carries.
// runtime/drawing/render/src/glass_veil.h explains it and computes the same maths on the CPU.

const float kMidLuminance = 0.17912878;  // sqrt(1.05 * 0.05) - 0.05: as far from black as from white

// x: the tone (0 black, 1 white), y: the amount (0 none ... 1 all the transmitted light replaced by the tone).
vec2 adaptiveVeil(float reflected, float through, float throughput, float text, float target) {
    float tone = text >= kMidLuminance ? 0.0 : 1.0;
    float glass = reflected + through;
    if ((max(glass, text) + 0.05) / (min(glass, text) + 0.05) >= target) return vec2(tone, 0.0);
    float wanted = tone == 0.0 ? (text + 0.05) / target - 0.05 : target * (text + 0.05) - 0.05;
    float veiled = reflected + throughput * tone;
    float span = tone == 0.0 ? max(glass - veiled, 1e-6) : min(glass - veiled, -1e-6);
    return vec2(tone, clamp((glass - wanted) / span, 0.0, 1.0));
}
