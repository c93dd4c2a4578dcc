#include "glass_group_field.h"

#include "glass_lens.h"

#include <glm/common.hpp>

#include <algorithm>

namespace glint {
namespace {

GroupFieldPoint memberAt(const LitSurface& member, glm::vec2 pixel) {
    const glm::vec2 halfSize = 0.5f * glm::vec2(member.rect.width, member.rect.height);
    const glm::vec2 local = pixel - (glm::vec2(member.rect.x, member.rect.y) + halfSize);
    GroupFieldPoint p;
    const float radius = std::min(member.shape.cornerRadius, std::min(halfSize.x, halfSize.y));
    p.distance = roundedRectDistance(local, halfSize, radius, p.gradient);
    p.bevelWidth = member.shape.bevelWidth;
    p.faceSlope = member.shape.curvature * glm::vec2(local.x / halfSize.x, -local.y / halfSize.y);
    p.opacity = member.opacity;
    p.emission = member.emission;
    return p;
}

GroupFieldPoint blend(const GroupFieldPoint& a, const GroupFieldPoint& b, float k) {
    const float h = k > 0.0f ? std::clamp(0.5f + 0.5f * (b.distance - a.distance) / k, 0.0f, 1.0f)
                             : (a.distance <= b.distance ? 1.0f : 0.0f);
    GroupFieldPoint m;
    m.distance = glm::mix(b.distance, a.distance, h) - k * h * (1.0f - h);
    m.gradient = glm::mix(b.gradient, a.gradient, h);
    m.bevelWidth = glm::mix(b.bevelWidth, a.bevelWidth, h);
    m.faceSlope = glm::mix(b.faceSlope, a.faceSlope, h);
    m.opacity = glm::mix(b.opacity, a.opacity, h);
    m.emission = glm::mix(b.emission, a.emission, h);
    return m;
}

}  // namespace

GroupMemberTexels groupMemberTexels(const GlassGroupDraw& group) {
    GroupMemberTexels texels;
    const int used = kGroupTexelsPerMember * static_cast<int>(group.members.size());
    texels.width = kGroupTexelsPerRow;
    texels.height = std::max((used + kGroupTexelsPerRow - 1) / kGroupTexelsPerRow, 1);
    texels.rgba.assign(static_cast<std::size_t>(4 * texels.width * texels.height), 0.0f);
    float* out = texels.rgba.data();
    for (const LitSurface& m : group.members) {
        const float member[4 * kGroupTexelsPerMember] = {
            m.rect.x, m.rect.y, m.rect.width, m.rect.height,
            m.shape.cornerRadius, m.shape.bevelWidth, m.shape.curvature, m.opacity,
            m.emission.r, m.emission.g, m.emission.b, 0.0f};
        out = std::copy(std::begin(member), std::end(member), out);
    }
    return texels;
}

LitSurface glassGroupSurface(const GlassGroupDraw& group) {
    const LitSurface& first = group.members.front();
    return {glassGroupBounds(group), first.shape, first.material, 1.0f};
}

GroupFieldPoint groupField(const GlassGroupDraw& group, glm::vec2 pixel) {
    if (group.members.empty()) return {};
    const float k = glassMergeRadius(group.spacing);
    GroupFieldPoint merged = memberAt(group.members[0], pixel);
    for (std::size_t i = 1; i < group.members.size(); ++i) merged = blend(merged, memberAt(group.members[i], pixel), k);
    return merged;
}

}  // namespace glint
