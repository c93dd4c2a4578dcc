// Height fields over a widget: the slope that tilts its normal (bump maps, relief text) and the parallax that
// shifts where its detail maps are read. runtime/render/height_field_reference.cpp computes the same maths on the CPU.

// Central differences of the height in the red channel (the seed's appendix A, with the two gradients kept apart):
// how much the height grows per texel along the texture's u and v.
vec2 heightGradient(sampler2D heights, vec2 uv, vec2 texel) {
    float du = 0.5 * (textureLod(heights, uv + vec2(texel.x, 0.0), 0.0).r - textureLod(heights, uv - vec2(texel.x, 0.0), 0.0).r);
    float dv = 0.5 * (textureLod(heights, uv + vec2(0.0, texel.y), 0.0).r - textureLod(heights, uv - vec2(0.0, texel.y), 0.0).r);
    return vec2(du, dv);
}

// Tilts `normal` by a height field whose slope along world x and y (y up) is `slope`, in pixels of height per pixel
// once scaled by `depthPixels`. Scaling by normal.z keeps the tilt in the surface's own frame on a bevel.
vec3 tiltedNormal(vec3 normal, vec2 slope, float depthPixels) {
    return normalize(normal - depthPixels * vec3(slope, 0.0) * normal.z);
}

// Parallax occlusion mapping. The relief's top (height 1) lies in the screen plane and its bottom (height 0)
// `depthPixels` below it; the view ray enters at `uv` and is marched down in kParallaxLayers equal layers until it
// passes under the height field, then the crossing is interpolated linearly between the last two layers
// (Tatarchuk 2006). Texture v grows downward as UI y does; `texel` is one pixel in texture units.
const int kParallaxLayers = 8;
vec2 parallaxUv(sampler2D heights, vec2 uv, vec2 texel, vec3 toViewer, float depthPixels) {
    // Going one unit down, the ray moves -toViewer.xy / toViewer.z sideways (world axes). Offset limiting
    // (Welsh 2004): at most one unit sideways per unit down, so grazing views do not tear the relief apart.
    vec2 sidewaysPerDepth = -toViewer.xy / max(toViewer.z, length(toViewer.xy));
    vec2 step = vec2(sidewaysPerDepth.x, -sidewaysPerDepth.y) * texel * (depthPixels / float(kParallaxLayers));
    float layerDepth = 1.0 / float(kParallaxLayers);
    vec2 at = uv;
    float rayDepth = 0.0;                              // below the top, in units of depthPixels
    float reliefDepth = 1.0 - textureLod(heights, at, 0.0).r;
    float previousGap = 0.0;                           // reliefDepth - rayDepth one layer up, > 0 above the relief
    for (int i = 0; i < kParallaxLayers && rayDepth < reliefDepth; ++i) {
        previousGap = reliefDepth - rayDepth;
        at += step;
        rayDepth += layerDepth;
        reliefDepth = 1.0 - textureLod(heights, at, 0.0).r;
    }
    if (rayDepth == 0.0) return uv;                    // the ray meets the relief at its top
    float overshoot = rayDepth - reliefDepth;          // >= 0: how far under the relief the last layer went
    return at - step * (overshoot / (overshoot + previousGap));
}
