// A lit widget surface: a rounded rectangle whose normal comes from its bevel profile and domed face.
// Opaque materials use shadeSurface; glass (GLINT_GLASS) shows what is behind it, blurred by frost.
// Optional features are compiled in by defines (runtime/render/program_variants.h), not chosen by uniform flags:
// a software rasteriser such as llvmpipe runs both sides of every branch, so a feature a surface lacks would
// still cost every pixel its texture reads. GLINT_BUMP_MAP, GLINT_NORMAL_MAP, GLINT_GLOSS_MAP, GLINT_PARALLAX
// (with a bump map), GLINT_TEXT_RELIEF, GLINT_GLASS with GLINT_LENS (liquid glass) and GLINT_DISPERSION,
// GLINT_GLASS_GROUP (the merged shape of a glass group, glass_group.glsl, instead of the instance's rectangle) and
// GLINT_ANISOTROPIC in shading.glsl.
#include "shape.glsl"
#include "shading.glsl"
#include "height_field.glsl"
#include "glass_lens.glsl"
#ifdef GLINT_VEIL
#include "glass_veil.glsl"
#endif
#ifdef GLINT_GLASS_GROUP
#include "glass_group.glsl"
#endif

in vec2 vLocal;
in vec2 vPixel;
flat in vec2 vHalfSize;
flat in vec4 vShape;             // corner radius, bevel profile (0 flat, 1 round, 2 chamfer), bevel width, curvature
flat in vec4 vAlbedoRoughness;
flat in vec4 vSpecularOpacity;
flat in vec4 vAttenuation;       // attDiffuse, attReflection, anisotropy, brush angle (radians)
flat in vec3 vEmission;          // linear radiance the surface gives off

uniform vec3 uViewerPosition;   // the eye, UI pixels: x right, y down, z out of the screen
// Surface detail maps over the widget's rectangle (a surface with maps is drawn on its own). With GLINT_PARALLAX
// they are read where the view ray meets the bump map's relief.
uniform sampler2D uBumpMap;     // height in the red channel
uniform vec2 uBumpTexel;        // 1 / size of the detail maps (one texel per pixel)
uniform float uBumpDepth;       // BUMP_DEPTH of the seed, 1.5 by default: pixels of relief at full height
uniform sampler2D uNormalMap;   // tangent space, x right, y up (OpenGL convention)
uniform sampler2D uGlossMap;    // scales the reflection term per texel, as the seed's texGlossMap does
uniform vec2 uViewportSize;
// Relief text: the surface shaded again over a label cut into it, its normal tilted by the label's blurred glyph
// coverage, held in window coordinates (y up, as the world frame) in a viewport-sized texture.
uniform sampler2D uTextRelief;    // height 0..1 in the red channel
uniform float uTextReliefDepth;   // pixels at full coverage: > 0 raised (embossed), < 0 cut in (engraved)
// Glass: drawn one panel at a time, with what is behind it in uBackdrop.
uniform float uTransmission;
uniform float uIndexOfRefraction;
uniform float uFrost;
uniform vec3 uTransmissionTint;
uniform sampler2D uBackdrop;    // what was drawn behind the panel, blurred; premultiplied, alpha = coverage
uniform vec2 uBackdropUvPerPixel;  // its coordinates of a window pixel: it may be reduced (render/blur.h)
uniform float uGlassThickness;  // pixels: how far refraction at the bevel shifts the content behind
uniform float uLensThickness;   // pixels: liquid glass's slab height, and the radius its rim is rounded over
uniform float uDispersion;      // the index's spread from red to blue
#ifdef GLINT_VEIL
uniform vec4 uTintLayer;        // the tinted variant's tint (linear) and how much of the light through it covers
flat in vec3 vVeil;             // the veil surface.vert.glsl chose: its tone, amount and shade (glass_veil.glsl)
#endif

out vec4 fragColor;

// Relief text is drawn where its height exceeds 1 / kTextReliefEdge; below that its slope is too small to show.
const float kTextReliefEdge = 64.0;
// An engraved letter's floor and shaded walls lie in its cut, where less of the environment reaches: they are darker
// by this much per pixel of depth (at most kMostOcclusion), so the letters read as filled shapes. The lit walls,
// which rise to the plate facing the light, are not.
const float kOcclusionPerPixel = 0.15;
const float kMostOcclusion = 0.6;
// The cut's walls hide the brightest of the environment from its floor: there its brightest channel is scaled down to
// at most this before the occlusion darkens it. Darkening alone left a highlight far above white still above white,
// so under a saturated highlight the floor tone-mapped to the plate's white and the letters vanished; at 1, the bloom
// that plate spreads over its letters still washed the floor out (docs/widgets.md, Relief text).
const float kBrightestInCut = 0.35;

#ifdef GLINT_TEXT_RELIEF
// How far inside an engraved letter a point is, from the blurred coverage: 0 outside, 1 inside, rising across the
// glyph's edge (where the field is 1/2) within about a blur's width, so nothing the cut does reaches the plate.
float insideCut(vec2 windowUv) {
    return smoothstep(0.25, 0.75, textureLod(uTextRelief, windowUv, 0.0).r);
}

// An engraved letter under the usual UI light, from the upper left (UI y down): its shaded walls, within `depth`
// pixels of the cut's edges toward that light (below its upper edges, right of its left edges), face away from it,
// and its lit walls, within half that of the edges away from it, face into it; all lie inside the glyph, so the cut
// shows one soft shade along its upper left and one lit edge along its lower right rather than a rim along each side
// of every edge, and vertical strokes have walls as horizontal ones do. The normal tilts 45 degrees on a wall: the
// slope of a cut as deep as its shadow is wide. Returns how much of the point is in the cut, on a shaded wall and on
// a lit wall.
const vec2 kTowardTheLight = vec2(-0.70710678, 0.70710678);  // window pixels, y up: up and to the left

vec3 engravedCut(vec2 windowUv, float depth) {
    float inside = insideCut(windowUv);
    vec2 toward = kTowardTheLight * depth / uViewportSize;
    float shadedWall = inside * (1.0 - insideCut(windowUv + toward));
    float litWall = inside * (1.0 - insideCut(windowUv - 0.5 * toward));
    return vec3(inside, shadedWall, litWall);
}
#endif

#ifdef GLINT_ANISOTROPIC
// Brushed metal's grooves: fine lines along the brush, each a little more or less reflective than the next and
// changing along its length, hashed from the position on the widget so that they stay on it. The anisotropic lobe
// alone only stretches the highlight, which a dark environment or a tint hides; the grooves show whatever the
// light, as the streaks of a real brushed plate do.
const float kGroovesPerPixel = 0.8;    // across the brush
const float kGrooveSegment = 48.0;     // pixels along the brush over which a groove keeps its depth
const float kGrooveReflection = 0.35;  // the reflection term varies by up to this much either way

float grooveHash(float n) {
    uint x = uint(int(n) + 0x8000) * 747796405u + 2891336453u;
    x = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
    return float((x >> 22u) ^ x) / 4294967295.0;
}

// -1 .. 1 at `local` (pixels from the widget's centre, y down) for a brush along `brushWorld` (world x/y, y up).
float brushGrooves(vec2 local, vec2 brushWorld) {
    vec2 along = vec2(brushWorld.x, -brushWorld.y);
    float across = dot(local, vec2(-along.y, along.x)) * kGroovesPerPixel;
    float line = floor(across);
    float segment = floor(dot(local, along) / kGrooveSegment + 7.0 * grooveHash(line));
    float here = grooveHash(line) + grooveHash(line + 4099.0 * segment);
    float next = grooveHash(line + 1.0) + grooveHash(line + 1.0 + 4099.0 * segment);
    return mix(here, next, smoothstep(0.0, 1.0, fract(across))) - 1.0;
}
#endif

#ifdef GLINT_GLASS
// What passes through glass of a variant: its tint layer over it, then the veil toward the tone.
vec3 veiled(vec3 transmitted) {
#ifdef GLINT_VEIL
    return mix(mix(transmitted, uTintLayer.rgb, uTintLayer.a), veilTone(vVeil, uTintLayer.rgb), vVeil.y);
#else
    return transmitted;
#endif
}

// Glass: Fresnel reflection of the front hemisphere, and through it the content behind the panel composited over
// the environment behind the device, seen along the refracted view ray (the seed's "glass shows what is behind").
vec3 shadeGlass(vec3 normal, vec3 toViewer, SurfaceMaterial m) {
    vec3 reflection = reflect(-toViewer, normal);
    float cosView = max(dot(normal, toViewer), 0.0);
    vec3 fresnel = fresnelSchlickRoughness(cosView, m.specularColor, m.roughness);
    vec3 refracted = refract(-toViewer, normal, 1.0 / uIndexOfRefraction);
    vec3 behindDevice = specularLight(refracted, uFrost);
    // The bevel bends the ray: shift where the content behind is read. Window coordinates have y up, as the
    // world frame does, and the backdrop is a copy of the frame in the same orientation.
    vec2 shift = (refracted.xy + toViewer.xy) * uGlassThickness;
    vec4 behind = texture(uBackdrop, (gl_FragCoord.xy + shift) * uBackdropUvPerPixel);
    vec3 transmitted = veiled((behind.rgb + (1.0 - behind.a) * behindDevice) * uTransmissionTint);
    return specularLight(reflection, m.roughness) * fresnel * m.attReflection +
           (1.0 - fresnel) * transmitted * uTransmission;
}

#ifdef GLINT_LENS
// Liquid glass: the lens's front face reflects the room along its own normal, strongest at the grazing rim
// (Fresnel), and shows what is behind it where the ray refracted through the slab meets the screen; where nothing
// is drawn there, the ray goes on out of the back face into the back hemisphere. With dispersion each colour is
// read where its own index bends it.
vec3 shadeLensGlass(vec2 outward, float inset, vec3 toViewer, SurfaceMaterial m) {
    vec3 normal = lensNormal(outward, inset, uLensThickness);
#ifdef GLINT_GLASS_GROUP
    // A group's `outward` is its field's gradient, shorter than 1 where members blend: the slab's slope there is
    // the rim's times the gradient's length, which the shortened tilt gives once the normal is unit again, so the
    // seam between fused members is a smooth saddle, not a crease.
    normal = normalize(normal);
#endif
    float height = lensHeight(inset, uLensThickness);
    vec3 reflection = reflect(-toViewer, normal);
    vec3 fresnel = fresnelSchlickRoughness(max(dot(normal, toViewer), 0.0), m.specularColor, m.roughness);
    vec3 behindDevice = specularLight(lensExitDirection(toViewer, normal, uIndexOfRefraction), uFrost);
#ifdef GLINT_DISPERSION
    vec3 behindColor, behindAlpha;
    for (int c = 0; c < 3; ++c) {
        float ior = uIndexOfRefraction + (float(c) - 1.0) * 0.5 * uDispersion;
        vec4 read = texture(uBackdrop, (gl_FragCoord.xy + lensOffset(toViewer, normal, height, ior)) * uBackdropUvPerPixel);
        behindColor[c] = read[c];
        behindAlpha[c] = read.a;
    }
    vec3 transmitted = veiled((behindColor + (1.0 - behindAlpha) * behindDevice) * uTransmissionTint);
#else
    vec2 offset = lensOffset(toViewer, normal, height, uIndexOfRefraction);
    vec4 behind = texture(uBackdrop, (gl_FragCoord.xy + offset) * uBackdropUvPerPixel);
    vec3 transmitted = veiled((behind.rgb + (1.0 - behind.a) * behindDevice) * uTransmissionTint);
#endif
    return specularLight(reflection, m.roughness) * fresnel * m.attReflection +
           (1.0 - fresnel) * transmitted * uTransmission;
}
#endif
#endif

void main() {
#ifdef GLINT_GLASS_GROUP
    // The instance covers the group's bounds; the shape, and what varies over it, comes from every member. The
    // gradient stands for the outward direction: the bevel's tilt shortens with it, and domedNormal makes the
    // normal unit again.
    GroupPoint group = groupField(vPixel);
    vec2 outward = group.gradient;
    float distance = group.distance;
    float bevelWidth = group.bevelWidth;
    vec2 faceSlope = group.faceSlope;
    float shapeOpacity = group.opacity;
    vec3 emission = group.emission;
#else
    float radius = min(vShape.x, min(vHalfSize.x, vHalfSize.y));
    vec2 outward;
    float distance = roundedRectDistance(vLocal, vHalfSize, radius, outward);
    float bevelWidth = vShape.z;
    // A paraboloid face: its slope grows linearly from the centre to the curvature at the edges (world y up).
    vec2 faceSlope = vShape.w * vec2(vLocal.x / vHalfSize.x, -vLocal.y / vHalfSize.y);
    float shapeOpacity = 1.0;
    vec3 emission = vEmission;
#endif
    float coverage = clamp(0.5 - distance, 0.0, 1.0);
    if (coverage <= 0.0) discard;

    SurfaceMaterial m;
    m.albedo = vAlbedoRoughness.rgb;
    m.roughness = vAlbedoRoughness.a;
    m.specularColor = vSpecularOpacity.rgb;
    m.attDiffuse = vAttenuation.x;
    m.attReflection = vAttenuation.y;
    m.anisotropy = vAttenuation.z;
    m.brushDirection = vec2(cos(vAttenuation.w), sin(vAttenuation.w));

    vec3 normal = domedNormal(bevelNormal(int(vShape.y + 0.5), bevelWidth, outward, max(-distance, 0.0)), faceSlope);
    // The eye sits at a finite distance in front of the screen, so reflections shift across the UI as they
    // would on a real device; the screen point is vPixel at z = 0, converted to world axes (y up).
    vec3 toEye = uViewerPosition - vec3(vPixel, 0.0);
    vec3 toViewer = normalize(vec3(toEye.x, -toEye.y, toEye.z));
    // Detail maps tile at one texel per pixel from the rectangle's corner, so relief keeps its scale whatever the
    // widget's size; texture v grows downward as UI y does. The screen axes serve as the tangent frame: widgets
    // lie in the screen plane. They are read at level 0: one texel per pixel is their scale, and a parallax-shifted
    // uv has no derivatives a mip level could be chosen by.
    vec2 uv = (vLocal + vHalfSize) * uBumpTexel;
#ifdef GLINT_PARALLAX
    uv = parallaxUv(uBumpMap, uv, uBumpTexel, toViewer, uBumpDepth);
#endif
#ifdef GLINT_NORMAL_MAP
    vec3 detail = textureLod(uNormalMap, uv, 0.0).xyz * 2.0 - 1.0;
    normal = normalize(normal + vec3(detail.xy, 0.0) * normal.z);
#endif
#ifdef GLINT_BUMP_MAP
    vec2 gradient = heightGradient(uBumpMap, uv, uBumpTexel);
    normal = tiltedNormal(normal, vec2(gradient.x, -gradient.y), uBumpDepth);  // world y against v
#endif
#ifdef GLINT_GLOSS_MAP
    m.attReflection *= textureLod(uGlossMap, uv, 0.0).r;
#endif
#ifdef GLINT_ANISOTROPIC
    m.attReflection *= 1.0 + kGrooveReflection * m.anisotropy * brushGrooves(vLocal, m.brushDirection);
#endif
#ifdef GLINT_TEXT_RELIEF
    vec3 plateNormal = normal;
    vec2 windowUv = gl_FragCoord.xy / uViewportSize;
    vec3 cut = vec3(0.0);  // engraved: in the cut, on a shaded wall, on a lit wall
    if (uTextReliefDepth < 0.0) {
        cut = engravedCut(windowUv, -uTextReliefDepth);
        // World x right and y up, as the window's: a lit wall faces up and to the left.
        normal = normalize(normal + vec3(kTowardTheLight * (cut.z - cut.y), 0.0) * normal.z);
    } else {
        normal = tiltedNormal(normal, heightGradient(uTextRelief, windowUv, 1.0 / uViewportSize), uTextReliefDepth);
    }
    // Only where the letters are: beyond the blurred coverage the surface drawn before shows, unchanged.
    float letters = clamp(textureLod(uTextRelief, windowUv, 0.0).r * kTextReliefEdge, 0.0, 1.0);
#endif

#if defined(GLINT_LENS)
    vec3 color = shadeLensGlass(outward, max(-distance, 0.0), toViewer, m) + emission;
#elif defined(GLINT_GLASS)
    vec3 color = shadeGlass(normal, toViewer, m) + emission;
#else
    vec3 color = shadeSurface(normal, toViewer, m) + emission;
#endif
#ifdef GLINT_TEXT_RELIEF
    float inShade = max(cut.x - cut.z, 0.0);  // the floor and the shaded walls
    color = mix(color, color * min(kBrightestInCut / max(max(color.r, color.g), max(color.b, 1e-6)), 1.0), inShade);
    color *= 1.0 - min(kOcclusionPerPixel * max(-uTextReliefDepth, 0.0), kMostOcclusion) * inShade;
#endif
    float alpha = coverage * vSpecularOpacity.a * shapeOpacity;
#ifdef GLINT_TEXT_RELIEF
    // Added onto the surface as it was first drawn (additive blending): the change the letters make, so that a
    // translucent surface is not composited a second time where they are.
    vec3 plate = shadeSurface(plateNormal, toViewer, m) + emission;
    fragColor = vec4((color - plate) * alpha * letters, 0.0);
#else
    fragColor = vec4(color * alpha, alpha);  // premultiplied
#endif
}
