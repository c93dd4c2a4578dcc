// The legibility guard's quad over a label's backing, and the measurement that decides the backing: the contrast
// of the text colour against what was drawn beneath the text (WCAG 2 contrast ratio), from 4x4 samples of the
// backdrop over the text box. The samples are the same for every pixel of the backing, so they are taken here,
// once per vertex, rather than by each of its pixels (16 taps a pixel was most of the text's cost on a software
// rasteriser); the backing's one opacity goes to legibility.frag.glsl.
#include "rect_quad.glsl"

uniform vec4 uRect;            // the backing: x, y, width, height in UI pixels, y down
uniform vec2 uViewportSize;    // UI pixels, which are window pixels
uniform vec4 uTextBox;         // x, y, width, height of the text in window pixels (y up)
uniform sampler2D uBackdrop;   // the frame so far, premultiplied, alpha = coverage
uniform vec3 uBackground;      // linear: what shows where nothing was drawn
uniform float uTextLuminance;  // relative luminance of the text colour
uniform float uTargetContrast; // 4.5 for WCAG AA

out vec2 vLocal;               // position relative to the backing's centre, UI pixels, y down
flat out float vBacking;       // the backing's grey: 0 behind light text, 1 behind dark text
flat out float vBackingAlpha;  // how much of it raises the contrast to the target (0: none needed)

float relativeLuminance(vec3 linear) { return dot(min(linear, vec3(1.0)), vec3(0.2126, 0.7152, 0.0722)); }

float contrast(float a, float b) { return (max(a, b) + 0.05) / (min(a, b) + 0.05); }

void main() {
    vec2 pixel = rectQuadCorner(uRect);
    vLocal = pixel - (uRect.xy + 0.5 * uRect.zw);
    gl_Position = uiToClip(pixel, uViewportSize);

    float backdrop = 0.0;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            vec2 at = uTextBox.xy + (vec2(i, j) + 0.5) / 4.0 * uTextBox.zw;
            vec4 drawn = textureLod(uBackdrop, at / uViewportSize, 0.0);
            backdrop += relativeLuminance(drawn.rgb + (1.0 - drawn.a) * uBackground);
        }
    }
    backdrop /= 16.0;
    // A dark backing behind light text, a light one behind dark text.
    bool lightText = uTextLuminance > 0.18;
    vBacking = lightText ? 0.0 : 1.0;
    vBackingAlpha = 0.0;
    if (contrast(uTextLuminance, backdrop) < uTargetContrast) {
        // The backdrop luminance that reaches the target, then the mix toward the backing that gets there.
        float wanted = lightText ? (uTextLuminance + 0.05) / uTargetContrast - 0.05
                                 : uTargetContrast * (uTextLuminance + 0.05) - 0.05;
        vBackingAlpha = clamp((backdrop - wanted) / (backdrop - vBacking), 0.0, 1.0);
    }
}
