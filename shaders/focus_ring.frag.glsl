// The keyboard focus indicator: a glowing band just outside the focused widget's edge. It is emissive, so it
// reads in any environment and blooms a little.
#include "shape.glsl"

in vec2 vLocal;

uniform vec2 uShapeHalfSize;
uniform float uCornerRadius;
uniform vec3 uColor;  // linear radiance
uniform float uOpacity;
uniform float uScale;  // framebuffer pixels per UI unit

out vec4 fragColor;

const float kGap = 2.0;    // UI units between the edge and the band
const float kWidth = 2.5;  // UI units

void main() {
    vec2 outward;
    float distance = roundedRectDistance(vLocal, uShapeHalfSize, min(uCornerRadius, min(uShapeHalfSize.x, uShapeHalfSize.y)),
                                         outward);
    float halfWidth = 0.5 * kWidth * uScale;
    float band = 1.0 - smoothstep(halfWidth - 0.5, halfWidth + 0.5, abs(distance - kGap * uScale - halfWidth));
    float alpha = band * uOpacity;
    if (alpha <= 0.0) discard;
    fragColor = vec4(uColor * alpha, alpha);
}
