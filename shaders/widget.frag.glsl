// A lit widget surface: a rounded rectangle whose normal comes from its bevel profile, shaded with
// C = D(n) * albedo * attDiffuse + S(r, roughness) * F * attReflection (seed eq. 4.4, CONVENTIONS.md).
#include "environment_lookup.glsl"

in vec2 vLocal;
in vec2 vPixel;

uniform vec2 uHalfSize;
uniform float uCornerRadius;
uniform int uBevelProfile;  // 0 flat, 1 round, 2 chamfer
uniform float uBevelWidth;
uniform float uCurvature;       // slope of the domed face at its edges; 0 is a flat face
uniform vec3 uViewerPosition;   // the eye, UI pixels: x right, y down, z out of the screen
uniform vec3 uAlbedo;
uniform vec3 uSpecularColor;
uniform float uRoughness;
uniform float uAttDiffuse;
uniform float uAttReflection;
uniform float uOpacity;

out vec4 fragColor;

const int kBevelFlat = 0;
const int kBevelRound = 1;

// Signed distance to the rounded rectangle (negative inside) and its outward unit gradient, screen axes.
float roundedRectDistance(vec2 p, vec2 halfSize, float radius, out vec2 outward) {
    vec2 q = abs(p) - halfSize + radius;
    vec2 side = vec2(p.x < 0.0 ? -1.0 : 1.0, p.y < 0.0 ? -1.0 : 1.0);
    if (q.x > 0.0 && q.y > 0.0) {
        outward = side * normalize(q);
        return length(q) - radius;
    }
    outward = q.x > q.y ? vec2(side.x, 0.0) : vec2(0.0, side.y);
    return max(q.x, q.y) - radius;
}

// The surface normal in the world frame (+y up, +z toward the viewer) at `inset` pixels inside the edge.
vec3 bevelNormal(vec2 outwardScreen, float inset) {
    if (uBevelProfile == kBevelFlat || uBevelWidth <= 0.0) return vec3(0.0, 0.0, 1.0);
    vec2 outward = vec2(outwardScreen.x, -outwardScreen.y);
    // s runs from 1 at the edge to 0 where the bevel meets the flat face.
    float s = clamp(1.0 - inset / uBevelWidth, 0.0, 1.0);
    if (uBevelProfile == kBevelRound) return vec3(outward * s, sqrt(max(1.0 - s * s, 0.0)));
    return s > 0.0 ? normalize(vec3(outward, 1.0)) : vec3(0.0, 0.0, 1.0);
}

// Tilts a bevel normal by the slope of the domed face. Adding slopes in this form stays finite where the
// bevel normal lies in the screen plane.
vec3 domedNormal(vec3 bevel, vec2 slope) {
    return normalize(vec3(bevel.xy + bevel.z * slope, bevel.z));
}

void main() {
    float radius = min(uCornerRadius, min(uHalfSize.x, uHalfSize.y));
    vec2 outward;
    float distance = roundedRectDistance(vLocal, uHalfSize, radius, outward);
    float coverage = clamp(0.5 - distance, 0.0, 1.0);
    if (coverage <= 0.0) discard;

    // A paraboloid face: its slope grows linearly from the centre to `uCurvature` at the edges (world y up).
    vec2 faceSlope = uCurvature * vec2(vLocal.x / uHalfSize.x, -vLocal.y / uHalfSize.y);
    vec3 normal = domedNormal(bevelNormal(outward, max(-distance, 0.0)), faceSlope);
    // The eye sits at a finite distance in front of the screen, so reflections shift across the UI as they
    // would on a real device; the screen point is vPixel at z = 0, converted to world axes (y up).
    vec3 toEye = uViewerPosition - vec3(vPixel, 0.0);
    vec3 toViewer = normalize(vec3(toEye.x, -toEye.y, toEye.z));
    vec3 reflection = reflect(-toViewer, normal);
    float cosView = max(dot(normal, toViewer), 0.0);
    // Schlick's Fresnel with the grazing peak limited on rough surfaces (Fdez-Aguera 2019).
    vec3 grazing = max(vec3(1.0 - uRoughness), uSpecularColor);
    vec3 fresnel = uSpecularColor + (grazing - uSpecularColor) * pow(1.0 - cosView, 5.0);

    vec3 color = diffuseLight(normal) * uAlbedo * uAttDiffuse +
                 specularLight(reflection, uRoughness) * fresnel * uAttReflection;
    float alpha = coverage * uOpacity;
    fragColor = vec4(color * alpha, alpha);  // premultiplied
}
