// Bloom, coming back up: a 3x3 tent filter of the smaller level, added onto this level (additive blending).
uniform sampler2D uSource;
uniform vec2 uSourceSize;
uniform vec2 uTargetSize;

out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / uTargetSize;
    vec2 t = 1.0 / uSourceSize;
    vec3 sum = texture(uSource, uv).rgb * 4.0;
    sum += (texture(uSource, uv + vec2(t.x, 0)).rgb + texture(uSource, uv - vec2(t.x, 0)).rgb +
            texture(uSource, uv + vec2(0, t.y)).rgb + texture(uSource, uv - vec2(0, t.y)).rgb) * 2.0;
    sum += texture(uSource, uv + t).rgb + texture(uSource, uv - t).rgb + texture(uSource, uv + vec2(t.x, -t.y)).rgb +
           texture(uSource, uv + vec2(-t.x, t.y)).rgb;
    fragColor = vec4(sum / 16.0, 1.0);
}
