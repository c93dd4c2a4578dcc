// A model's surface, shaded by the same function as every widget (shading.glsl).
#include "shading.glsl"

in vec3 vWorldPosition;
in vec3 vWorldNormal;

uniform vec3 uCameraPosition;
uniform SurfaceMaterial uMaterial;
uniform float uOpacity;

out vec4 fragColor;

void main() {
    vec3 normal = normalize(vWorldNormal);
    vec3 toViewer = normalize(uCameraPosition - vWorldPosition);
    if (dot(normal, toViewer) < 0.0) normal = -normal;  // the inside of the spout and lid, seen from outside
    vec3 color = shadeSurface(normal, toViewer, uMaterial);
    fragColor = vec4(color * uOpacity, uOpacity);
}
