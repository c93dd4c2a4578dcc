// One direction of a separable Gaussian blur. Taps fall between texel pairs so that bilinear filtering does
// half the work (two texels per fetch).
uniform sampler2D uSource;
uniform vec2 uSourceSize;  // texels, the target's size too
uniform vec2 uDirection;   // (1, 0) or (0, 1), in source texels
uniform float uSigma;      // source texels

out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / uSourceSize;
    if (uSigma < 0.5) {
        fragColor = texture(uSource, uv);
        return;
    }
    int radius = int(min(ceil(3.0 * uSigma), 48.0));
    vec4 sum = texture(uSource, uv);
    float total = 1.0;
    for (int i = 1; i <= radius; i += 2) {
        float w0 = exp(-float(i * i) / (2.0 * uSigma * uSigma));
        float w1 = exp(-float((i + 1) * (i + 1)) / (2.0 * uSigma * uSigma));
        float w = w0 + w1;
        float offset = (float(i) * w0 + float(i + 1) * w1) / w;
        vec2 step = uDirection * offset / uSourceSize;
        sum += w * (texture(uSource, uv + step) + texture(uSource, uv - step));
        total += 2.0 * w;
    }
    fragColor = sum / total;
}
