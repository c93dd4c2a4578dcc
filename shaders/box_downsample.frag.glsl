// Reduces the source by uFactor (2 or 4) with a box filter: target texel i is the mean of the source texels
// [f i, f i + f) in each direction, read as (f/2)^2 bilinear taps that each fall between four texels.
uniform sampler2D uSource;
uniform vec2 uSourceSize;  // texels
uniform int uFactor;

out vec4 fragColor;

void main() {
    vec2 centre = gl_FragCoord.xy * float(uFactor);  // source texels: (i + 0.5) f is the middle of the block
    int taps = uFactor / 2;
    vec4 sum = vec4(0.0);
    for (int y = 0; y < taps; ++y) {
        for (int x = 0; x < taps; ++x) {
            vec2 offset = vec2(float(2 * x - taps + 1), float(2 * y - taps + 1));
            sum += texture(uSource, (centre + offset) / uSourceSize);
        }
    }
    fragColor = sum / float(taps * taps);
}
