// Bloom, going down the chain after the prefilter: a 13-tap filter (Jimenez 2014) that halves the resolution.
uniform sampler2D uSource;
uniform vec2 uSourceSize;
uniform vec2 uTargetSize;

out vec4 fragColor;

vec3 tap(vec2 uv) { return texture(uSource, uv).rgb; }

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
