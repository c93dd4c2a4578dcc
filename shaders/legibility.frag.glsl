// The legibility guard's backing behind a label, as opaque as legibility.vert.glsl measured it must be to raise
// the text's contrast to the target, with a feathered edge.
#include "shape.glsl"

in vec2 vLocal;
flat in float vBacking;
flat in float vBackingAlpha;

uniform vec2 uHalfSize;
uniform float uCornerRadius;
uniform float uOpacity;

out vec4 fragColor;

void main() {
    vec2 outward;
    float distance = roundedRectDistance(vLocal, uHalfSize, min(uCornerRadius, min(uHalfSize.x, uHalfSize.y)), outward);
    // A feathered edge: the backing reads as a soft shadow, not a box.
    float coverage = smoothstep(1.0, -4.0, distance) * vBackingAlpha * uOpacity;
    if (coverage <= 0.0) discard;
    fragColor = vec4(vec3(vBacking) * coverage, coverage);
}
