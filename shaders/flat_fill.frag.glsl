// A container's plain background: its colour over a rounded rectangle, unlit, antialiased at the edge.
#include "shape.glsl"

in vec2 vLocal;

uniform vec2 uShapeHalfSize;
uniform float uCornerRadius;
uniform vec4 uColor;  // linear colour, and its alpha times the widget's opacity

out vec4 fragColor;

void main() {
    vec2 outward;
    float distance = roundedRectDistance(vLocal, uShapeHalfSize, min(uCornerRadius, min(uShapeHalfSize.x, uShapeHalfSize.y)),
                                         outward);
    float alpha = (1.0 - smoothstep(-0.5, 0.5, distance)) * uColor.a;
    if (alpha <= 0.0) discard;
    fragColor = vec4(uColor.rgb * alpha, alpha);
}
