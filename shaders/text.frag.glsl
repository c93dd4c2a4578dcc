// Glyph coverage from the atlas, in the label's colour (linear, premultiplied).
in vec2 vAtlasUv;
flat in vec4 vColor;  // linear RGB, alpha

uniform sampler2D uAtlas;

out vec4 fragColor;

void main() {
    float coverage = texture(uAtlas, vAtlasUv).r * vColor.a;
    fragColor = vec4(vColor.rgb * coverage, coverage);
}
