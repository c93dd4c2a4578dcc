// A glass group's merged shape (GLINT_GLASS_GROUP): the smooth minimum of its members' rounded-rectangle distances,
// folded over every member in order, with their bevels, domes, opacities and emissions blended by the same weights.
// runtime/drawing/render/src/glass_group_field.h computes the same maths on the CPU and explains it.
// Needs shape.glsl.

// Three texels a member, kGroupTexelsPerRow to a row: (x, y, width, height) in UI pixels; (corner radius, bevel
// width, curvature, opacity); (emission rgb, unused). The texture grows by rows, so a group has no most members.
const int kGroupTexelsPerRow = 768;
uniform highp sampler2D uGroupMembers;
uniform int uGroupCount;
uniform float uGroupMergeRadius;  // k of the smooth minimum, twice the group's spacing

struct GroupPoint {
    float distance;   // negative inside the merged shape
    // The distance's gradient, screen axes (y down): a unit vector pointing out of one member, shorter where members
    // blend (zero on the seam between two overlapping members, where the slab's height has its saddle).
    vec2 gradient;
    float bevelWidth;
    vec2 faceSlope;   // the dome's slope, world axes (y up)
    float opacity;
    vec3 emission;
};

vec4 groupTexel(int index) {
    return texelFetch(uGroupMembers, ivec2(index % kGroupTexelsPerRow, index / kGroupTexelsPerRow), 0);
}

GroupPoint groupMember(int member, vec2 pixel) {
    vec4 rect = groupTexel(3 * member);
    vec4 shape = groupTexel(3 * member + 1);
    vec2 halfSize = 0.5 * rect.zw;
    vec2 local = pixel - (rect.xy + halfSize);
    GroupPoint p;
    p.distance = roundedRectDistance(local, halfSize, min(shape.x, min(halfSize.x, halfSize.y)), p.gradient);
    p.bevelWidth = shape.y;
    p.faceSlope = shape.z * vec2(local.x / halfSize.x, -local.y / halfSize.y);
    p.opacity = shape.w;
    p.emission = groupTexel(3 * member + 2).rgb;
    return p;
}

// The polynomial smooth minimum of a (what the members before gave) and b (the next member): h = clamp(0.5 + 0.5
// (b - a) / k, 0, 1), d = mix(b, a, h) - k h (1 - h). Its gradient is exactly mix(grad b, grad a, h), so the
// same h blends every other value; farther apart than k the nearer shape is all there is.
GroupPoint groupBlend(GroupPoint a, GroupPoint b, float k) {
    float h = k > 0.0 ? clamp(0.5 + 0.5 * (b.distance - a.distance) / k, 0.0, 1.0) : (a.distance <= b.distance ? 1.0 : 0.0);
    GroupPoint m;
    m.distance = mix(b.distance, a.distance, h) - k * h * (1.0 - h);
    m.gradient = mix(b.gradient, a.gradient, h);
    m.bevelWidth = mix(b.bevelWidth, a.bevelWidth, h);
    m.faceSlope = mix(b.faceSlope, a.faceSlope, h);
    m.opacity = mix(b.opacity, a.opacity, h);
    m.emission = mix(b.emission, a.emission, h);
    return m;
}

GroupPoint groupField(vec2 pixel) {
    GroupPoint merged = groupMember(0, pixel);
    for (int member = 1; member < uGroupCount; ++member) {
        merged = groupBlend(merged, groupMember(member, pixel), uGroupMergeRadius);
    }
    return merged;
}
