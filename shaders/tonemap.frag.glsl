// HDR frame -> display: the background under everything, bloom, exposure, tone mapping, sRGB encoding, and a
// triangular dither before quantising to the output format's levels (8-bit, or the seed's RGB565 with its
// banding; the target is 8-bit either way).
// The tone map (GLINT_TONE_ACES, GLINT_TONE_REINHARD, GLINT_TONE_CLAMP; none: the highlight shoulder), GLINT_DITHER
// and GLINT_BLOOM select the variant (runtime/render/program_variants.h): branches would run every operator.
uniform sampler2D uHdrFrame;   // premultiplied, alpha = coverage of the widgets
uniform sampler2D uBloom;      // half resolution
uniform vec2 uViewportSize;
uniform vec3 uBackground;      // linear
uniform float uBloomStrength;
uniform float uExposureScale;  // 2^EV
uniform vec3 uQuantisationSteps;  // 1/255 per channel, or 1/31, 1/63, 1/31 for RGB565

out vec4 fragColor;

// Identity below the knee keeps authored UI colours exact; above it a C1-continuous shoulder approaches 1:
// knee + (1 - knee) (1 - exp(-t)), t = (x - knee) / (1 - knee). exp(-t) is taken as 1 / (the degree-5 Taylor
// polynomial of exp(t)), within 0.26/255 of the exponential for every t >= 0: exp() is an exp2 polynomial too
// on a software rasteriser, and this pass runs over every pixel of the frame.
vec3 highlightShoulder(vec3 x) {
    const float knee = 0.8;
    vec3 t = max(x - knee, 0.0) / (1.0 - knee);
    vec3 growth = 1.0 + t * (1.0 + t * (1.0 / 2.0 + t * (1.0 / 6.0 + t * (1.0 / 24.0 + t * (1.0 / 120.0)))));
    return min(x, vec3(knee)) + (1.0 - knee) * (1.0 - 1.0 / growth);
}

// Narkowicz 2015 fit of the ACES reference rendering transform.
vec3 acesFilmic(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The sRGB curve with its power 1/2.4 fitted by three square roots (x^1/2, x^1/4, x^1/8): within 0.2/255 of
// the exact curve above 0.01 and 0.4/255 at the foot of the power segment, under the dither's +-1 step. A
// software rasteriser evaluates pow() as exp2(log2(x) / 2.4) over every pixel of the frame (bench/README.md).
vec3 encodeSrgb(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);
    vec3 power = 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3;
    return mix(12.92 * c, power, step(vec3(0.0031308), c));
}

// Deterministic per-pixel noise in [0, 1) so that the same frame dithers the same way every time.
float hash(vec2 p) {
    vec3 p3 = fract(vec3(p.xyx) * 0.1031);
    p3 += dot(p3, p3.yzx + 33.33);
    return fract((p3.x + p3.y) * p3.z);
}

void main() {
    vec4 scene = texelFetch(uHdrFrame, ivec2(gl_FragCoord.xy), 0);
    vec3 hdr = scene.rgb + (1.0 - scene.a) * uBackground;
#ifdef GLINT_BLOOM
    hdr += texture(uBloom, gl_FragCoord.xy / uViewportSize).rgb * uBloomStrength;
#endif
    hdr *= uExposureScale;
#if defined(GLINT_TONE_ACES)
    vec3 mapped = acesFilmic(hdr);
#elif defined(GLINT_TONE_REINHARD)
    vec3 mapped = hdr / (1.0 + hdr);
#elif defined(GLINT_TONE_CLAMP)
    vec3 mapped = hdr;
#else
    vec3 mapped = highlightShoulder(hdr);
#endif
    vec3 display = encodeSrgb(mapped);
#ifdef GLINT_DITHER
    // Triangular noise of +-1 step of the output format hides banding in smooth reflections (seed section 6.2).
    float noise = hash(gl_FragCoord.xy) + hash(gl_FragCoord.xy + 17.0) - 1.0;
#else
    float noise = 0.0;
#endif
    vec3 quantised = floor(display / uQuantisationSteps + 0.5 + noise) * uQuantisationSteps;
    fragColor = vec4(clamp(quantised, 0.0, 1.0), 1.0);
}
