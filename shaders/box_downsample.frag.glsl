// Reduces the source by uFactor (2 or 4) with a box filter: target texel i is the mean of the source texels
// [f i, f i + f) in each direction, read as four bilinear taps f/4 texels either side of the block's middle:
// for a factor of 2 they fall on the four texel centres, for 4 each between the four texels of a quarter block.
// Four fixed taps, not a loop over the factor: a software rasteriser runs a loop of uniform length with
// per-lane masks.
uniform sampler2D uSource;
uniform vec2 uSourceSize;  // texels
uniform int uFactor;

out vec4 fragColor;

void main() {
    vec2 centre = gl_FragCoord.xy * float(uFactor);  // source texels: (i + 0.5) f is the middle of the block
    float d = 0.25 * float(uFactor);
    vec2 texel = 1.0 / uSourceSize;
    fragColor = 0.25 * (texture(uSource, (centre + vec2(-d, -d)) * texel) + texture(uSource, (centre + vec2(d, -d)) * texel) +
                        texture(uSource, (centre + vec2(-d, d)) * texel) + texture(uSource, (centre + vec2(d, d)) * texel));
}
