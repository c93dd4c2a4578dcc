// The soft shadow under a lifted widget: the widget's rounded rectangle, dropped by half its lift down and as far
// right, and blurred over the lift, so a widget that rises casts a wider, lighter shadow.
#include "shape.glsl"

in vec2 vLocal;

uniform vec2 uHalfSize;      // of the quad, which is the widget grown by the blur
uniform vec2 uShapeHalfSize; // of the widget itself
uniform float uCornerRadius;
uniform float uLift;
uniform float uOpacity;

out vec4 fragColor;

void main() {
    vec2 outward;
    // Screen y is down: the shadow falls below and to the right, away from the usual UI light from the upper left that
    // engraved letters are cut under (widget.frag.glsl).
    vec2 p = vLocal - vec2(0.5 * uLift, 0.5 * uLift);
    float distance = roundedRectDistance(p, uShapeHalfSize, min(uCornerRadius, min(uShapeHalfSize.x, uShapeHalfSize.y)),
                                         outward);
    float blur = max(uLift, 1.0);
    float darkness = 0.5 * (1.0 - smoothstep(-blur, blur, distance)) * uOpacity / (1.0 + 0.05 * uLift);
    if (darkness <= 0.0) discard;
    fragColor = vec4(0.0, 0.0, 0.0, darkness);
}
