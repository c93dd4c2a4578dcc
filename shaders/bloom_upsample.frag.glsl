// Bloom, coming back up: this level plus the sum of the levels below it, read through a 3x3 tent
// ([1 2 1] / 4 in each direction, which four bilinear taps half a texel off each axis give: each tap averages
// two texels, the taps' mean weights the middle one twice). Four taps rather than nine: on a software
// rasteriser every tap costs the same, and this pass covers the largest level.
uniform sampler2D uSource;  // the sum below, half this size
uniform vec2 uSourceSize;
uniform sampler2D uLevel;   // this level alone, this size
uniform vec2 uTargetSize;

out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / uTargetSize;
    vec2 h = 0.5 / uSourceSize;
    vec3 below = texture(uSource, uv + vec2(-h.x, -h.y)).rgb + texture(uSource, uv + vec2(h.x, -h.y)).rgb +
                 texture(uSource, uv + vec2(-h.x, h.y)).rgb + texture(uSource, uv + vec2(h.x, h.y)).rgb;
    fragColor = vec4(texelFetch(uLevel, ivec2(gl_FragCoord.xy), 0).rgb + 0.25 * below, 1.0);
}
