// The shape of a widget surface: a rounded rectangle, its bevel profile and a gently domed face.
// Positions are UI pixels relative to the rectangle's centre, y down; normals are in the world frame (y up).

const int kBevelFlat = 0;
const int kBevelRound = 1;

// Signed distance to the rounded rectangle (negative inside) and its outward unit gradient, screen axes.
float roundedRectDistance(vec2 p, vec2 halfSize, float radius, out vec2 outward) {
    vec2 q = abs(p) - halfSize + radius;
    vec2 side = vec2(p.x < 0.0 ? -1.0 : 1.0, p.y < 0.0 ? -1.0 : 1.0);
    if (q.x > 0.0 && q.y > 0.0) {
        outward = side * normalize(q);
        return length(q) - radius;
    }
    outward = q.x > q.y ? vec2(side.x, 0.0) : vec2(0.0, side.y);
    return max(q.x, q.y) - radius;
}

// The normal at `inset` pixels inside the edge for a bevel `bevelWidth` wide.
vec3 bevelNormal(int profile, float bevelWidth, vec2 outwardScreen, float inset) {
    if (profile == kBevelFlat || bevelWidth <= 0.0) return vec3(0.0, 0.0, 1.0);
    vec2 outward = vec2(outwardScreen.x, -outwardScreen.y);
    // s runs from 1 at the edge to 0 where the bevel meets the face.
    float s = clamp(1.0 - inset / bevelWidth, 0.0, 1.0);
    if (profile == kBevelRound) return vec3(outward * s, sqrt(max(1.0 - s * s, 0.0)));
    return s > 0.0 ? normalize(vec3(outward, 1.0)) : vec3(0.0, 0.0, 1.0);
}

// Tilts a bevel normal by the slope of the domed face. Adding slopes in this form stays finite where the
// bevel normal lies in the screen plane.
vec3 domedNormal(vec3 bevel, vec2 slope) {
    return normalize(vec3(bevel.xy + bevel.z * slope, bevel.z));
}
