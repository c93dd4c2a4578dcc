#include "post_pass.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace glint {
namespace {

// The variant for the UI's tone map, dither and bloom.
unsigned postFeatures(const DisplayDeclaration& display, const LightingDeclaration& lighting) {
    unsigned features = 0;
    switch (lighting.toneMap) {
        case ToneMapOperator::Highlight: break;
        case ToneMapOperator::Aces: features |= kPostAces; break;
        case ToneMapOperator::Reinhard: features |= kPostReinhard; break;
        case ToneMapOperator::Clamp: features |= kPostClamp; break;
    }
    if (display.dither) features |= kPostDither;
    if (display.bloom > 0.0f) features |= kPostBloom;
    return features;
}

}  // namespace

Result<bool> PostPass::prepare() {
    Result<const gl::Program*> built = programs_.get(kPostDither);
    if (!built) return Error{built.error()};
    return true;
}

Result<bool> PostPass::draw(GLuint framebuffer, const Inputs& in, const std::optional<std::vector<gl::WindowRect>>& parts) {
    const DisplayDeclaration& display = *in.display;
    Result<const gl::Program*> program = programs_.get(postFeatures(display, *in.lighting));
    if (!program) return Error{program.error()};
    const gl::Program& post = *program.value();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, in.size.width, in.size.height);
    glUseProgram(post.name());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, in.scene);
    glUniform1i(post.uniform("uHdrFrame"), 0);
    // Without bloom, the variant reads no glow.
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, display.bloom > 0.0f ? in.glow : 0);
    glUniform1i(post.uniform("uBloom"), 1);
    glUniform2f(post.uniform("uViewportSize"), static_cast<float>(in.size.width), static_cast<float>(in.size.height));
    glUniform3fv(post.uniform("uBackground"), 1, glm::value_ptr(in.background));
    glUniform1f(post.uniform("uBloomStrength"), display.bloom);
    glUniform1f(post.uniform("uExposureScale"), std::exp2(in.lighting->exposureEv));
    const glm::vec3 steps = display.output == OutputFormat::Rgb565 ? glm::vec3(1.0f / 31.0f, 1.0f / 63.0f, 1.0f / 31.0f)
                                                                   : glm::vec3(1.0f / 255.0f);
    glUniform3fv(post.uniform("uQuantisationSteps"), 1, glm::value_ptr(steps));
    gl::drawFullscreenInside(parts);
    return true;
}

}  // namespace glint
