// Glyph quads: positions in UI pixels (y down), atlas coordinates in texels.
layout(location = 0) in vec2 aPixel;
layout(location = 1) in vec2 aAtlasTexel;

uniform vec2 uViewportSize;
uniform vec2 uAtlasSize;

out vec2 vAtlasUv;

void main() {
    vAtlasUv = aAtlasTexel / uAtlasSize;
    gl_Position = vec4(2.0 * aPixel.x / uViewportSize.x - 1.0, 1.0 - 2.0 * aPixel.y / uViewportSize.y, 0.0, 1.0);
}
