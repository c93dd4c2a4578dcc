// Lookups into the shared lighting maps (CONVENTIONS.md). Both maps are equirect: row 0 is +y, the centre
// column is -z, u grows toward +x. The specular map holds the roughness chain in its mip levels: level k is
// prefiltered for roughness k / uSpecularMaxLevel, so trilinear filtering interpolates between roughnesses.
uniform sampler2D uSpecularMap;
uniform sampler2D uDiffuseMap;
uniform float uSpecularMaxLevel;
// d_map = R0 * R^-1 * d: turns a device-frame direction into the frame the environment was captured in.
uniform mat3 uLookupRotation;

const float PI = 3.14159265358979;

vec2 equirectUv(vec3 direction) {
    vec3 d = normalize(direction);
    // theta = acos(y), phi = atan(x, -z); u = phi / 2pi + 0.5, v = theta / pi
    return vec2(atan(d.x, -d.z) / (2.0 * PI) + 0.5, acos(clamp(d.y, -1.0, 1.0)) / PI);
}

// What a white Lambertian surface with normal n shows (irradiance / pi).
vec3 diffuseLight(vec3 normal) {
    return textureLod(uDiffuseMap, equirectUv(uLookupRotation * normal), 0.0).rgb;
}

// Prefiltered radiance around the reflection vector for a perceptual roughness in [0, 1].
vec3 specularLight(vec3 reflection, float roughness) {
    return textureLod(uSpecularMap, equirectUv(uLookupRotation * reflection),
                      clamp(roughness, 0.0, 1.0) * uSpecularMaxLevel).rgb;
}
