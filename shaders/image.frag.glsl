// An image widget: the picture (sRGB-encoded texels) drawn into its rectangle, in linear light.
in vec2 vLocal;

uniform vec2 uHalfSize;
uniform sampler2D uImage;
uniform float uOpacity;

out vec4 fragColor;

vec3 decodeSrgb(vec3 c) { return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c)); }

void main() {
    vec2 uv = vLocal / (2.0 * uHalfSize) + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) discard;
    vec4 texel = texture(uImage, uv);
    float alpha = texel.a * uOpacity;
    fragColor = vec4(decodeSrgb(texel.rgb) * alpha, alpha);
}
