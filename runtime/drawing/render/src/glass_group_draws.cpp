// A glass group's merged shape: its members in a float texture, one surface over the group's bounds whose fragment
// shader evaluates every member's distance (shaders/glass_group.glsl), drawn as glass over the backdrop or, with
// reduced transparency, as an opaque plate.
#include "renderer_impl.h"

#include "glass_group_field.h"

namespace glint {

void Renderer::Impl::bindGroupMembers() {
    const gl::Program& p = *surfaceProgram;
    glActiveTexture(GL_TEXTURE7);
    glBindTexture(GL_TEXTURE_2D, groupMembers);
    glUniform1i(p.uniform("uGroupMembers"), 7);
    glUniform1i(p.uniform("uGroupCount"), groupMemberCount);
    glUniform1f(p.uniform("uGroupMergeRadius"), groupMergeRadius);
}

void Renderer::Impl::drawGlassGroup(const GlassGroupDraw& group, int blur) {
    flushSurfaces();
    if (group.members.empty()) return;
    const GroupMemberTexels texels = groupMemberTexels(group);
    if (groupMembers == 0) glGenTextures(1, &groupMembers);
    {
        const gl::UploadBinding binding(groupMembers);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, texels.width, texels.height, 0, GL_RGBA, GL_FLOAT, texels.rgba.data());
        gl::setClampedSampling(GL_NEAREST, GL_NEAREST);
    }
    groupMemberCount = static_cast<int>(group.members.size());
    groupMergeRadius = glassMergeRadius(group.spacing);
    const LitSurface merged = glassGroupSurface(group);
    if (merged.material.transmission > 0.0f) {
        drawGlass(merged, blur, kSurfaceGlassGroup);
        return;
    }
    if (!useSurfaceProgram(shadingFeatures(merged.material) | kSurfaceGlassGroup)) return;
    bindGroupMembers();
    surfaces.append(merged);
    drawQueuedInstances();
}

}  // namespace glint
