// The legibility guard's quad over a label's backing, and the measurement that decides it (legibility.glsl). The
// samples are the same for every pixel of the backing, so they are taken here, once per vertex, rather than by each
// of its pixels (16 taps a pixel was most of the text's cost on a software rasteriser); the backing's one opacity
// goes to legibility.frag.glsl.
#include "rect_quad.glsl"
#include "legibility.glsl"

uniform vec4 uRect;            // the backing: x, y, width, height in UI pixels, y down
uniform vec2 uViewportSize;    // UI pixels, which are window pixels
uniform vec4 uTextBox;         // x, y, width, height of the text in window pixels (y up)
uniform sampler2D uBackdrop;   // the frame so far, premultiplied, alpha = coverage
uniform vec3 uBackground;      // linear: what shows where nothing was drawn
uniform vec3 uTextColor;       // linear
uniform float uTargetContrast; // 4.5 for WCAG AA

flat out float vBacking;       // the backing's grey: 0 behind light text, 1 behind dark text
flat out float vBackingAlpha;  // how much of it raises the contrast to the target (0: none needed)

void main() {
    vec2 pixel = rectQuadCorner(uRect);
    gl_Position = uiToClip(pixel, uViewportSize);
    float backdrop = backdropLuminance(uBackdrop, uTextBox, uViewportSize, uBackground);
    Legibility guard = legibility(uTextColor, backdrop, uTargetContrast);
    vBacking = guard.backing;
    vBackingAlpha = guard.backingAlpha;
}
