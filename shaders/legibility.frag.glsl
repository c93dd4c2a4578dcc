// The legibility guard: behind a label, measure the contrast of the text colour against what was drawn there
// (WCAG 2 contrast ratio) and, when it is below the target, draw a backing that raises it to the target.
// Every pixel of one label takes the same 4x4 samples, so the whole backing has one opacity.
#include "shape.glsl"

in vec2 vLocal;

uniform vec2 uHalfSize;
uniform float uCornerRadius;
uniform vec4 uTextBox;         // x, y, width, height of the text in window pixels (y up)
uniform sampler2D uBackdrop;   // the frame so far, premultiplied, alpha = coverage
uniform vec2 uViewportSize;
uniform vec3 uBackground;      // linear: what shows where nothing was drawn
uniform float uTextLuminance;  // relative luminance of the text colour
uniform float uTargetContrast; // 4.5 for WCAG AA
uniform float uOpacity;

out vec4 fragColor;

float relativeLuminance(vec3 linear) { return dot(min(linear, vec3(1.0)), vec3(0.2126, 0.7152, 0.0722)); }

float contrast(float a, float b) { return (max(a, b) + 0.05) / (min(a, b) + 0.05); }

void main() {
    float backdrop = 0.0;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            vec2 pixel = uTextBox.xy + (vec2(i, j) + 0.5) / 4.0 * uTextBox.zw;
            vec4 drawn = texture(uBackdrop, pixel / uViewportSize);
            backdrop += relativeLuminance(drawn.rgb + (1.0 - drawn.a) * uBackground);
        }
    }
    backdrop /= 16.0;
    // A dark backing behind light text, a light one behind dark text.
    bool lightText = uTextLuminance > 0.18;
    float backing = lightText ? 0.0 : 1.0;
    float alpha = 0.0;
    if (contrast(uTextLuminance, backdrop) < uTargetContrast) {
        // The backdrop luminance that reaches the target, then the mix toward `backing` that gets there.
        float wanted = lightText ? (uTextLuminance + 0.05) / uTargetContrast - 0.05
                                 : uTargetContrast * (uTextLuminance + 0.05) - 0.05;
        alpha = clamp((backdrop - wanted) / (backdrop - backing), 0.0, 1.0);
    }
    vec2 outward;
    float distance = roundedRectDistance(vLocal, uHalfSize, min(uCornerRadius, min(uHalfSize.x, uHalfSize.y)), outward);
    // A feathered edge: the backing reads as a soft shadow, not a box.
    float coverage = smoothstep(1.0, -4.0, distance) * alpha * uOpacity;
    if (coverage <= 0.0) discard;
    fragColor = vec4(vec3(backing) * coverage, coverage);
}
