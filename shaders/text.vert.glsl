// Glyph quads: positions in UI pixels (y down), atlas coordinates in texels. Under the legibility guard
// (uTargetContrast above 0) the colour's tone is moved as legibility.glsl decides, once per vertex from the same
// samples of the backdrop the backing measures.
#include "legibility.glsl"

layout(location = 0) in vec2 aPixel;
layout(location = 1) in vec2 aAtlasTexel;

uniform vec2 uViewportSize;
uniform vec2 uAtlasSize;
uniform vec4 uColor;           // linear RGB, alpha
uniform float uTargetContrast; // 0: the colour as it is
uniform sampler2D uBackdrop;   // the frame so far, premultiplied, alpha = coverage
uniform vec4 uTextBox;         // x, y, width, height of the text in window pixels (y up)
uniform vec3 uBackground;      // linear: what shows where nothing was drawn

out vec2 vAtlasUv;
flat out vec4 vColor;

void main() {
    vAtlasUv = aAtlasTexel / uAtlasSize;
    gl_Position = vec4(2.0 * aPixel.x / uViewportSize.x - 1.0, 1.0 - 2.0 * aPixel.y / uViewportSize.y, 0.0, 1.0);
    vColor = uColor;
    if (uTargetContrast > 0.0) {
        float backdrop = backdropLuminance(uBackdrop, uTextBox, uViewportSize, uBackground);
        vColor.rgb = legibility(uColor.rgb, backdrop, uTargetContrast).color;
    }
}
