// The lens of liquid glass: a slab `thickness` pixels high with its edge rounded over a quarter circle, bending what
// is behind it toward the rim by Snell's law. runtime/drawing/render/src/glass_lens.h explains the optics and
// computes the same maths on the CPU.

float lensHeight(float inset, float thickness) {
    if (inset <= 0.0) return 0.0;
    if (inset >= thickness) return thickness;
    float fromCentre = thickness - inset;
    return sqrt(thickness * thickness - fromCentre * fromCentre);
}

// World axes (y up); `outwardScreen` has y down.
vec3 lensNormal(vec2 outwardScreen, float inset, float thickness) {
    float s = clamp(1.0 - inset / thickness, 0.0, 1.0);
    return vec3(outwardScreen.x * s, -outwardScreen.y * s, sqrt(max(1.0 - s * s, 0.0)));
}

vec2 lensSidewaysPerHeight(vec3 toViewer, vec3 normal, float ior) {
    vec3 inside = refract(-toViewer, normal, 1.0 / ior);
    return inside.xy / max(-inside.z, 1e-4);
}

// Window pixels (y up) to add to where what is behind is read.
vec2 lensOffset(vec3 toViewer, vec3 normal, float height, float ior) {
    return height * (lensSidewaysPerHeight(toViewer, normal, ior) - lensSidewaysPerHeight(toViewer, vec3(0.0, 0.0, 1.0), ior));
}

vec3 lensExitDirection(vec3 toViewer, vec3 normal, float ior) {
    vec3 inside = refract(-toViewer, normal, 1.0 / ior);
    vec3 outside = refract(inside, vec3(0.0, 0.0, 1.0), ior);
    return outside == vec3(0.0) ? vec3(inside.xy, -inside.z) : outside;
}
