// The veil of adaptive glass: the least mix of what passes through the glass toward black (under light text) or
// white (under dark text) that brings the glass to the target contrast with the text it carries; tinted glass mixes
// toward a deeper or paler shade of its tint where that reaches the target.
// runtime/drawing/render/src/glass_veil.h explains it and computes the same maths on the CPU.

const float kMidLuminance = 0.17912878;  // sqrt(1.05 * 0.05) - 0.05: as far from black as from white

const float kDeepShade = 0.5;   // the tinted variant's dark tone: its tint scaled by this
const float kPaleShade = 0.5;   // its light tone: its tint mixed toward white by this

// x: the tone (0 black, 1 white), y: the amount (0 none ... 1 all the transmitted light replaced by the tone), z: 1
// where the tone is the tint's shade. `shades`: the luminances of the dark and light tones (0 and 1 untinted).
vec3 adaptiveVeil(float reflected, float through, float throughput, float text, float target, vec2 shades) {
    float tone = text >= kMidLuminance ? 0.0 : 1.0;
    float glass = reflected + through;
    if ((max(glass, text) + 0.05) / (min(glass, text) + 0.05) >= target) return vec3(tone, 0.0, 0.0);
    float wanted = tone == 0.0 ? (text + 0.05) / target - 0.05 : target * (text + 0.05) - 0.05;
    float shade = tone == 0.0 ? shades.x : shades.y;
    float shadeVeiled = reflected + throughput * shade;
    bool shaded = shade != tone && (tone == 0.0 ? shadeVeiled <= wanted : shadeVeiled >= wanted);
    float veiled = shaded ? shadeVeiled : reflected + throughput * tone;
    float span = tone == 0.0 ? max(glass - veiled, 1e-6) : min(glass - veiled, -1e-6);
    return vec3(tone, clamp((glass - wanted) / span, 0.0, 1.0), shaded ? 1.0 : 0.0);
}

// The colour of the veil's tone for glass of tint `tint` (black where there is none).
vec3 veilTone(vec3 veil, vec3 tint) {
    vec3 shade = veil.x == 0.0 ? kDeepShade * tint : mix(tint, vec3(1.0), kPaleShade);
    return mix(vec3(veil.x), shade, veil.z);
}
