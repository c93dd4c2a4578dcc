// The shading function of every lit surface (CONVENTIONS.md, seed eq. 4.4 extended):
// C = D(n) * albedo * attDiffuse + S(r, roughness) * F * attReflection.
// runtime/render/shading_reference.cpp computes the same maths on the CPU; tests compare the two.
#include "environment_lookup.glsl"

struct SurfaceMaterial {
    vec3 albedo;
    vec3 specularColor;  // Schlick's F0
    float roughness;     // perceptual
    float attDiffuse;
    float attReflection;
    float anisotropy;    // 0 isotropic ... 1 strongly stretched along the brush direction
    vec2 brushDirection; // unit, world x/y
};

// Schlick's Fresnel with the grazing value limited on rough surfaces (Fdez-Aguera 2019).
vec3 fresnelSchlickRoughness(float cosView, vec3 f0, float roughness) {
    vec3 grazing = max(vec3(1.0 - roughness), f0);
    // (1 - cos)^5 as products: pow() is exp2(5 log2 x) on a software rasteriser.
    float x = 1.0 - cosView, x2 = x * x;
    return f0 + (grazing - f0) * (x2 * x2 * x);
}

// Brushed metal: the highlight is stretched along the brush direction, so average the prefiltered reflection
// over reflection vectors fanned out along that tangent (a stretched lobe).
vec3 anisotropicSpecular(vec3 reflection, vec3 normal, SurfaceMaterial m) {
    vec3 tangent = normalize(vec3(m.brushDirection, 0.0) - normal * dot(vec3(m.brushDirection, 0.0), normal));
    float spread = m.anisotropy * (0.15 + 0.6 * m.roughness);
    vec3 sum = vec3(0.0);
    const int kTaps = 7;
    for (int i = 0; i < kTaps; ++i) {
        float t = (float(i) / float(kTaps - 1)) * 2.0 - 1.0;
        sum += specularLight(normalize(reflection + tangent * (t * spread)), m.roughness * (1.0 - 0.5 * m.anisotropy));
    }
    return sum / float(kTaps);
}

vec3 shadeSurface(vec3 normal, vec3 toViewer, SurfaceMaterial m) {
    vec3 reflection = reflect(-toViewer, normal);
    float cosView = max(dot(normal, toViewer), 0.0);
    vec3 fresnel = fresnelSchlickRoughness(cosView, m.specularColor, m.roughness);
    // Brushed metal (anisotropy > 0) is a variant of its own: a software rasteriser would pay for the stretched
    // lobe's taps on every surface if it were a branch.
#ifdef GLINT_ANISOTROPIC
    vec3 specular = anisotropicSpecular(reflection, normal, m);
#else
    vec3 specular = specularLight(reflection, m.roughness);
#endif
    return diffuseLight(normal) * m.albedo * m.attDiffuse + specular * fresnel * m.attReflection;
}
