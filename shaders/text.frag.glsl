// Glyph coverage from the atlas, in the label's colour (linear, premultiplied).
in vec2 vAtlasUv;

uniform sampler2D uAtlas;
uniform vec4 uColor;  // linear RGB, alpha

out vec4 fragColor;

void main() {
    float coverage = texture(uAtlas, vAtlasUv).r * uColor.a;
    fragColor = vec4(uColor.rgb * coverage, coverage);
}
