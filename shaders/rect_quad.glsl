// The quad a vertex shader draws over a rectangle, four vertices as a triangle strip: each corner grown by a pixel
// so that the fragment shader can antialias the edge. Shared by quad.vert.glsl and surface.vert.glsl.
const vec2 kCorners[4] = vec2[4](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0), vec2(1.0, 1.0));
const float kAntialiasMargin = 1.0;

// The UI position (pixels, y down) of corner gl_VertexID of `rect` (x, y, width, height).
vec2 rectQuadCorner(vec4 rect) {
    vec2 halfSize = 0.5 * rect.zw;
    return rect.xy + halfSize + (2.0 * kCorners[gl_VertexID] - 1.0) * (halfSize + kAntialiasMargin);
}

// A UI position to clip space.
vec4 uiToClip(vec2 pixel, vec2 viewportSize) {
    return vec4(2.0 * pixel.x / viewportSize.x - 1.0, 1.0 - 2.0 * pixel.y / viewportSize.y, 0.0, 1.0);
}
