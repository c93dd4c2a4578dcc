// The legibility guard's backing: a soft shadow (or a pale glow behind dark text) that follows the glyphs, their
// coverage blurred (uGlyphField), as opaque next to the strokes as legibility.vert.glsl measured it must be to
// raise the text's contrast to the target, and fading out a few sigma from them: no box or pill around the words.
flat in float vBacking;
flat in float vBackingAlpha;

uniform sampler2D uGlyphField;  // the run's glyph coverage blurred, viewport-sized, in its red channel
uniform vec2 uFieldSize;        // window pixels
uniform float uOpacity;

out vec4 fragColor;

// Beside a stroke the blurred coverage is about a half; the backing is full there and out to where it falls to a
// tenth (a sigma and more from the stroke), then fades with it.
const float kFieldToBacking = 10.0;

void main() {
    if (vBackingAlpha <= 0.0) discard;
    float field = texture(uGlyphField, gl_FragCoord.xy / uFieldSize).r;
    float coverage = clamp(field * kFieldToBacking, 0.0, 1.0) * vBackingAlpha * uOpacity;
    if (coverage <= 0.0) discard;
    fragColor = vec4(vec3(vBacking) * coverage, coverage);
}
