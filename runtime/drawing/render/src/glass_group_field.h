#pragma once
// A glass group's merged shape in C++, the maths of shaders/glass_group.glsl line for line, and the texture the
// shader reads its members from: tests/render/glass_group_test.cpp pins the shader to it.
//
// Each member is a rounded rectangle with its signed distance d_i (negative inside). The group's distance folds a
// polynomial smooth minimum over the members in order, d = smin(...smin(smin(d_0, d_1), d_2)..., d_n-1), with
//     h = clamp(0.5 + 0.5 (b - a) / k, 0, 1),   smin(a, b) = mix(b, a, h) - k h (1 - h)
// and k = 2 * spacing (glassMergeRadius). Where |a - b| >= k the nearer shape is all there is, so members farther
// apart than twice the spacing keep their own outlines; at the middle of a gap g both distances are g / 2 and the
// blend takes k / 4 = spacing / 2 off, so a bridge joins two members exactly when g < spacing, and thickens as they
// close, like two drops fusing. The gradient of smin is exactly mix(grad b, grad a, h); the same weight blends
// the members' bevels, domes, opacities and emissions, so nothing jumps across a seam. The lens (glass_lens.h)
// reads the inset -d as it reads a single rectangle's, and tilts its normal along the gradient: the slab's height
// is h(-d), so its slope is h'(-d) |grad d|, the rim's slope shortened where members blend; on the seam between two
// overlapping members the gradient vanishes and the slab has a smooth saddle there rather than a crease.
//
// Cost: every pixel of the group's bounds (glassGroupBounds) evaluates every member, three texel reads and one
// rounded-rectangle distance each, so a group of n members over an area A costs about n * A of the work one
// rectangle does over A, on top of the glass shading done once per pixel.
#include "widgets/draw_list.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace glint {

// Texels of the member texture per row (shaders/glass_group.glsl's kGroupTexelsPerRow): rows are added as a group
// grows, so a group has no most members (up to the driver's texture height, 768 * 16384 / 3 members at least).
inline constexpr int kGroupTexelsPerRow = 768;
inline constexpr int kGroupTexelsPerMember = 3;

// The RGBA32F texels the shader reads, row after row of kGroupTexelsPerRow (the last row padded with zeros):
// per member (x, y, width, height), (corner radius, bevel width, curvature, opacity), (emission rgb, 0).
struct GroupMemberTexels {
    int width = 0, height = 0;
    std::vector<float> rgba;
};
GroupMemberTexels groupMemberTexels(const GlassGroupDraw& group);

// The one surface a group is drawn as: over its bounds (glassGroupBounds), of its first member's material and
// bevel profile, at full opacity (the members' opacities and emissions come from the texture).
LitSurface glassGroupSurface(const GlassGroupDraw& group);

// The merged shape at `pixel` (UI pixels, y down), as groupField in the shader computes it.
struct GroupFieldPoint {
    float distance = 0.0f;  // negative inside
    glm::vec2 gradient{0.0f};  // of the distance, screen axes: unit out of one member, shorter where they blend
    float bevelWidth = 0.0f;
    glm::vec2 faceSlope{0.0f};  // world axes (y up)
    float opacity = 0.0f;
    glm::vec3 emission{0.0f};
};
GroupFieldPoint groupField(const GlassGroupDraw& group, glm::vec2 pixel);

}  // namespace glint
