// One quad over a rectangle given as uniforms, grown by a pixel on each side so the fragment shader can antialias
// the edge: shadows, focus rings, images.
#include "rect_quad.glsl"

uniform vec4 uRect;          // x, y, width, height in UI pixels, y down
uniform vec2 uViewportSize;  // UI pixels

out vec2 vLocal;  // position relative to the rectangle's centre, UI pixels, y down
out vec2 vPixel;  // position in the UI, pixels, y down

void main() {
    vec2 pixel = rectQuadCorner(uRect);
    vLocal = pixel - (uRect.xy + 0.5 * uRect.zw);
    vPixel = pixel;
    gl_Position = uiToClip(pixel, uViewportSize);
}
