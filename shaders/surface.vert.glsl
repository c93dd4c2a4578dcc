// Lit surfaces, instanced: every surface of a batch is one instance of a quad, its shape and material given as
// per-instance attributes, so a thousand buttons cost one draw call. Glass of a variant (GLINT_VEIL) measures
// what is behind it here, once per vertex rather than per pixel, and chooses its veil (glass_veil.glsl).
#include "rect_quad.glsl"
#ifdef GLINT_VEIL
#include "shading.glsl"
#include "glass_veil.glsl"
#endif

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

#ifdef GLINT_VEIL
uniform vec3 uViewerPosition;    // UI pixels: x right, y down, z out of the screen
uniform float uTransmission;
uniform float uIndexOfRefraction;
uniform float uFrost;
uniform vec3 uTransmissionTint;
uniform sampler2D uBackdrop;       // what was drawn behind the panel, blurred; premultiplied, alpha = coverage
uniform vec2 uBackdropUvPerPixel;
uniform vec4 uTintLayer;           // the tinted variant's tint (linear) and how much of the light it covers
uniform vec4 uLegibleText;         // the text the glass carries (linear), and the contrast it needs (0: no veil)
flat out vec3 vVeil;               // the veil's tone, amount and whether the tone is the tint's shade

// The mean of 8x8 reads of the backdrop spread over the panel is what passes through its flat middle; the veil
// brings the middle as drawn (that light, the room reflected, and the tint layer) to the text's contrast.
vec3 measuredVeil(vec4 rect) {
    if (uLegibleText.a <= 0.0) return vec3(0.0);
    vec3 toEye = uViewerPosition - vec3(rect.xy + 0.5 * rect.zw, 0.0);
    vec3 toViewer = normalize(vec3(toEye.x, -toEye.y, toEye.z));
    float roughness = aAlbedoRoughness.a;
    vec3 fresnel = fresnelSchlickRoughness(toViewer.z, aSpecularOpacity.rgb, roughness);
    vec3 reflected = specularLight(reflect(-toViewer, vec3(0.0, 0.0, 1.0)), roughness) * fresnel * aAttenuation.y;
#ifdef GLINT_LENS
    vec3 behindDevice = specularLight(-toViewer, uFrost);  // a flat slab's ray leaves as it came
#else
    vec3 behindDevice = specularLight(refract(-toViewer, vec3(0.0, 0.0, 1.0), 1.0 / uIndexOfRefraction), uFrost);
#endif
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 8; ++j) {
        for (int i = 0; i < 8; ++i) {
            vec2 pixel = rect.xy + (vec2(i, j) + 0.5) / 8.0 * rect.zw;
            vec4 read = textureLod(uBackdrop, vec2(pixel.x, uViewportSize.y - pixel.y) * uBackdropUvPerPixel, 0.0);
            sum += read.rgb + (1.0 - read.a) * behindDevice;
        }
    }
    vec3 through = mix(sum / 64.0 * uTransmissionTint, uTintLayer.rgb, uTintLayer.a);
    vec3 throughput = (1.0 - fresnel) * uTransmission;
    const vec3 kLuminance = vec3(0.2126, 0.7152, 0.0722);
    float tint = dot(uTintLayer.rgb, kLuminance);
    vec2 shades = uTintLayer.a > 0.0 ? vec2(kDeepShade * tint, tint + kPaleShade * (1.0 - tint)) : vec2(0.0, 1.0);
    return adaptiveVeil(dot(reflected, kLuminance), dot(throughput * through, kLuminance), dot(throughput, kLuminance),
                        dot(min(uLegibleText.rgb, vec3(1.0)), kLuminance), uLegibleText.a, shades);
}
#endif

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
#ifdef GLINT_VEIL
    vVeil = measuredVeil(aRect);
#endif
    gl_Position = uiToClip(pixel, uViewportSize);
}
