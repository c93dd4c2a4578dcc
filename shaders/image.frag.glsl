// An image widget: the picture drawn into its rectangle, in linear light. Its texture is sRGB8_ALPHA8, so the
// sampler decodes each texel before filtering: blending between texels and mip levels happens in linear light,
// as it would for light itself, and no pow() runs per pixel.
in vec2 vLocal;

uniform vec2 uHalfSize;
uniform sampler2D uImage;
uniform float uOpacity;

out vec4 fragColor;

void main() {
    vec2 uv = vLocal / (2.0 * uHalfSize) + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) discard;
    vec4 texel = texture(uImage, uv);
    float alpha = texel.a * uOpacity;
    fragColor = vec4(texel.rgb * alpha, alpha);
}
