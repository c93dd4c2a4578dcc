// Bloom's first step: keep only what exceeds the threshold (radiance above 1.0 glows, as the seed's future work
// asks) while going straight to quarter resolution: four bilinear taps cover the 4x4 source texels of each target
// texel, so no light is skipped and the full-resolution frame is read once.
uniform sampler2D uSource;
uniform vec2 uSourceSize;
uniform vec2 uTargetSize;
uniform float uThreshold;

out vec4 fragColor;

vec3 bright(vec3 c) {
    float brightness = max(c.r, max(c.g, c.b));
    return c * (max(brightness - uThreshold, 0.0) / max(brightness, 1e-4));
}

void main() {
    vec2 uv = gl_FragCoord.xy / uTargetSize;
    vec2 t = 1.0 / uSourceSize;
    vec3 sum = bright(texture(uSource, uv + t * vec2(-1.0, -1.0)).rgb) + bright(texture(uSource, uv + t * vec2(1.0, -1.0)).rgb) +
               bright(texture(uSource, uv + t * vec2(-1.0, 1.0)).rgb) + bright(texture(uSource, uv + t * vec2(1.0, 1.0)).rgb);
    fragColor = vec4(0.25 * sum, 1.0);
}
