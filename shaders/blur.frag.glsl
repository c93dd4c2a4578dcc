// One direction of a separable Gaussian blur. Taps fall between texel pairs so that bilinear filtering does
// half the work (two texels per fetch); the offsets and weights come from gaussianTaps (runtime/render/blur.h).
uniform sampler2D uSource;
uniform vec2 uSourceSize;  // texels, the target's size too
uniform vec2 uDirection;   // (1, 0) or (0, 1), in source texels
uniform float uCentreWeight;
uniform int uPairs;
uniform float uOffsets[24];  // GaussianTaps::kMaxPairs
uniform float uWeights[24];

out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / uSourceSize;
    vec4 sum = uCentreWeight * texture(uSource, uv);
    for (int k = 0; k < uPairs; ++k) {
        vec2 step = uDirection * (uOffsets[k] / uSourceSize);
        sum += uWeights[k] * (texture(uSource, uv + step) + texture(uSource, uv - step));
    }
    fragColor = sum;
}
