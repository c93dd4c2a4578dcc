// One quad over a rectangle given as uniforms, grown by a pixel on each side so the fragment shader can antialias
// the edge: shadows, focus rings, legibility backings, images.
uniform vec4 uRect;          // x, y, width, height in UI pixels, y down
uniform vec2 uViewportSize;  // UI pixels

out vec2 vLocal;  // position relative to the rectangle's centre, UI pixels, y down
out vec2 vPixel;  // position in the UI, pixels, y down

const vec2 kCorners[4] = vec2[4](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0), vec2(1.0, 1.0));
const float kAntialiasMargin = 1.0;

void main() {
    vec2 halfSize = 0.5 * uRect.zw;
    vec2 centre = uRect.xy + halfSize;
    vec2 pixel = centre + (2.0 * kCorners[gl_VertexID] - 1.0) * (halfSize + kAntialiasMargin);
    vLocal = pixel - centre;
    vPixel = pixel;
    gl_Position = vec4(2.0 * pixel.x / uViewportSize.x - 1.0, 1.0 - 2.0 * pixel.y / uViewportSize.y, 0.0, 1.0);
}
