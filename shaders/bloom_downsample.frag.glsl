// Bloom, going down the chain: a 13-tap filter (Jimenez 2014) that halves the resolution. The first step keeps
// only what exceeds the threshold: radiance above 1.0 glows, as the seed's future work asks.
uniform sampler2D uSource;
uniform vec2 uSourceSize;
uniform vec2 uTargetSize;
uniform float uThreshold;  // < 0 on the steps after the first

out vec4 fragColor;

vec3 tap(vec2 uv) {
    vec3 c = texture(uSource, uv).rgb;
    if (uThreshold < 0.0) return c;
    float brightness = max(c.r, max(c.g, c.b));
    return c * (max(brightness - uThreshold, 0.0) / max(brightness, 1e-4));
}

void main() {
    vec2 uv = gl_FragCoord.xy / uTargetSize;
    vec2 t = 1.0 / uSourceSize;
    vec3 a = tap(uv + t * vec2(-2, 2)), b = tap(uv + t * vec2(0, 2)), c = tap(uv + t * vec2(2, 2));
    vec3 d = tap(uv + t * vec2(-2, 0)), e = tap(uv), f = tap(uv + t * vec2(2, 0));
    vec3 g = tap(uv + t * vec2(-2, -2)), h = tap(uv + t * vec2(0, -2)), i = tap(uv + t * vec2(2, -2));
    vec3 j = tap(uv + t * vec2(-1, 1)), k = tap(uv + t * vec2(1, 1));
    vec3 l = tap(uv + t * vec2(-1, -1)), m = tap(uv + t * vec2(1, -1));
    vec3 sum = e * 0.125 + (a + c + g + i) * 0.03125 + (b + d + f + h) * 0.0625 + (j + k + l + m) * 0.125;
    fragColor = vec4(sum, 1.0);
}
