// Bloom, coming back up: the smaller level read through a 3x3 tent ([1 2 1] / 4 in each direction, which
// four bilinear taps half a texel off each axis give: each tap averages two texels, the taps' mean weights the
// middle one twice) and added onto this level (additive blending). Four taps rather than nine: on a software
// rasteriser every tap costs the same, and this pass covers the largest level.
uniform sampler2D uSource;
uniform vec2 uSourceSize;
uniform vec2 uTargetSize;

out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / uTargetSize;
    vec2 h = 0.5 / uSourceSize;
    vec3 sum = texture(uSource, uv + vec2(-h.x, -h.y)).rgb + texture(uSource, uv + vec2(h.x, -h.y)).rgb +
               texture(uSource, uv + vec2(-h.x, h.y)).rgb + texture(uSource, uv + vec2(h.x, h.y)).rgb;
    fragColor = vec4(0.25 * sum, 1.0);
}
