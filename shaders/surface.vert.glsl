// Lit surfaces, instanced: every surface of a batch is one instance of a quad, its shape and material given as
// per-instance attributes, so a thousand buttons cost one draw call.
#include "rect_quad.glsl"

layout(location = 0) in vec4 aRect;            // x, y, width, height in UI pixels, y down
layout(location = 1) in vec4 aShape;           // corner radius, bevel profile, bevel width, curvature
layout(location = 2) in vec4 aAlbedoRoughness;
layout(location = 3) in vec4 aSpecularOpacity;
layout(location = 4) in vec4 aAttenuation;     // attDiffuse, attReflection, anisotropy, brush angle (radians)
layout(location = 5) in vec4 aEmission;        // linear rgb, unused

uniform vec2 uViewportSize;  // UI pixels

out vec2 vLocal;  // position relative to the rectangle's centre, UI pixels, y down
out vec2 vPixel;  // position in the UI, pixels, y down
flat out vec2 vHalfSize;
flat out vec4 vShape;
flat out vec4 vAlbedoRoughness;
flat out vec4 vSpecularOpacity;
flat out vec4 vAttenuation;
flat out vec3 vEmission;

void main() {
    vec2 halfSize = 0.5 * aRect.zw;
    vec2 pixel = rectQuadCorner(aRect);
    vLocal = pixel - (aRect.xy + halfSize);
    vPixel = pixel;
    vHalfSize = halfSize;
    vShape = aShape;
    vAlbedoRoughness = aAlbedoRoughness;
    vSpecularOpacity = aSpecularOpacity;
    vAttenuation = aAttenuation;
    vEmission = aEmission.rgb;
    gl_Position = uiToClip(pixel, uViewportSize);
}
