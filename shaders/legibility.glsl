// The legibility guard's decision, made alike by the glyphs' vertex shader (text.vert.glsl), which moves the text's
// tone, and its backing's (legibility.vert.glsl): the WCAG 2 contrast of the text colour against the mean of 4x4
// samples of what was drawn beneath the text box. Below the target, the text's own tone moves first (its colour
// mixed toward white when it is lighter than the backdrop, toward black when darker, just far enough); only where
// even white or black would not reach the target does the colour stay and a backing go beneath the glyphs.
// runtime/drawing/render/src/legibility.cpp makes the same decision on the CPU for `glint lint --contrast`.

float relativeLuminance(vec3 linear) { return dot(min(linear, vec3(1.0)), vec3(0.2126, 0.7152, 0.0722)); }

float contrastRatio(float a, float b) { return (max(a, b) + 0.05) / (min(a, b) + 0.05); }

// The mean relative luminance of the frame so far over `textBox` (window pixels, y up); the backdrop is
// premultiplied with coverage in alpha, `background` shows where nothing was drawn.
float backdropLuminance(sampler2D backdrop, vec4 textBox, vec2 viewportSize, vec3 background) {
    float sum = 0.0;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            vec2 at = textBox.xy + (vec2(i, j) + 0.5) / 4.0 * textBox.zw;
            vec4 drawn = textureLod(backdrop, at / viewportSize, 0.0);
            sum += relativeLuminance(drawn.rgb + (1.0 - drawn.a) * background);
        }
    }
    return sum / 16.0;
}

struct Legibility {
    vec3 color;          // the text's colour, its tone moved when that alone reaches the target
    float backing;       // the backing's grey: 0 (a shadow) behind light text, 1 behind dark text
    float backingAlpha;  // how much of it brings the backdrop to the target (0: none is needed)
};

Legibility legibility(vec3 text, float backdrop, float target) {
    Legibility result = Legibility(text, 0.0, 0.0);
    float luminance = relativeLuminance(text);
    if (contrastRatio(luminance, backdrop) >= target) return result;
    bool lighter = luminance >= backdrop;
    // The luminance the text needs against this backdrop, and the mix toward white or black that gives it
    // (luminance is linear in the colour, so the mix is exact).
    float wanted = lighter ? target * (backdrop + 0.05) - 0.05 : (backdrop + 0.05) / target - 0.05;
    if (lighter && wanted <= 1.0) {
        result.color = mix(text, vec3(1.0), (wanted - luminance) / max(1.0 - luminance, 1e-6));
        return result;
    }
    if (!lighter && wanted >= 0.0) {
        result.color = text * (wanted / max(luminance, 1e-6));
        return result;
    }
    // The backdrop luminance that reaches the target with the text as it is, and the mix toward the backing that
    // gets there.
    result.backing = lighter ? 0.0 : 1.0;
    float needed = lighter ? (luminance + 0.05) / target - 0.05 : target * (luminance + 0.05) - 0.05;
    result.backingAlpha = clamp((backdrop - needed) / (backdrop - result.backing), 0.0, 1.0);
    return result;
}
