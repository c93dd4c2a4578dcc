// Text in the scene: runs drawn behind one shared capture of what is beneath them, the legibility guard's backing,
// and engraved or embossed letters shaded through the surface beneath them.
#include "renderer_impl.h"

#include <glint/Color.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace glint {
namespace {

constexpr float kLegibilityContrast = 4.5f;  // WCAG 2 AA for body text

}  // namespace

TextReach Renderer::Impl::textReach(bool guard) const {
    return [this, guard](const TextRun& run) {
        Rect reach = text->inkBounds(run);
        float grow = 2.0f;
        if (run.relief) grow += 3.0f * std::max(kReliefMinimumWallSigma, kReliefWallPerFontPixel * run.fontSize) + 2.0f;
        else if (guard) reach = unite(reach, backingRect(text->textBounds(run)));
        return Rect{reach.x - grow, reach.y - grow, reach.width + 2.0f * grow, reach.height + 2.0f * grow};
    };
}

void Renderer::Impl::drawTextRuns(const std::vector<const TextRun*>& runs) {
    std::vector<const TextRun*> flat;
    for (const TextRun* run : runs) {
        if (!run->relief) {
            flat.push_back(run);
            continue;
        }
        useCommandClip(run->clip);
        drawReliefText(*run);
    }
    if (flat.empty()) return;
    if (legibilityGuard) {
        Rect covered = backingRect(text->textBounds(*flat.front()));
        for (const TextRun* run : flat) covered = unite(covered, backingRect(text->textBounds(*run)));
        captureBackdrop(covered, 1.0f);
        scene.bind();
    }
    for (const TextRun* run : flat) {
        useCommandClip(run->clip);  // deferred runs of several scroll views share the capture
        drawText(*run);
    }
}

void Renderer::Impl::drawReliefText(const TextRun& run) {
    if (!reliefHeight.ensure(size) || !reliefScratch.ensure(size)) {
        reportOnce("the RGBA16F relief text targets are incomplete on " + backend.description());
        return;
    }
    const TextReliefDraw& relief = *run.relief;
    const float sigma = std::max(kReliefMinimumWallSigma, kReliefWallPerFontPixel * run.fontSize);
    const Rect bounds = text->textBounds(run);
    // The blur reads 3 sigma beyond what it writes: clear twice as far as the field reaches.
    const float reach = 3.0f * sigma + 2.0f;
    const WindowRect field = toWindow(bounds, reach, size), cleared = toWindow(bounds, 2.0f * reach, size);
    if (field.width <= 0 || field.height <= 0) return;
    glEnable(GL_SCISSOR_TEST);
    glScissor(cleared.x, cleared.y, cleared.width, cleared.height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    for (const gl::ColorTarget* target : {&reliefScratch, &reliefHeight}) {
        target->bind();
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glScissor(field.x, field.y, field.width, field.height);
    TextRun coverage = run;  // white glyphs: the red channel is their coverage
    coverage.color = glm::vec4(1.0f);
    coverage.opacity = 1.0f;
    text->drawGlyphs(coverage, viewport());
    glBindVertexArray(emptyVertexArray);
    glDisable(GL_BLEND);
    glUseProgram(blurProgram.name());
    gl::blurPass(blurProgram, reliefHeight, reliefScratch, {1.0f, 0.0f}, sigma);
    gl::blurPass(blurProgram, reliefScratch, reliefHeight, {0.0f, 1.0f}, sigma);
    glEnable(GL_BLEND);

    scene.bind();
    clipScene(field);
    const Material& material = relief.surface.material;
    const DetailMaps maps = loadDetailMaps(material);
    if (!useSurfaceProgram(shadingFeatures(material) | maps.features | kSurfaceTextRelief)) {
        clipScene();
        return;
    }
    const gl::Program& p = *surfaceProgram;
    bindDetailMaps(maps, material);
    glActiveTexture(GL_TEXTURE6);
    glBindTexture(GL_TEXTURE_2D, reliefHeight.texture());
    glUniform1i(p.uniform("uTextRelief"), 6);
    glUniform1f(p.uniform("uTextReliefDepth"), relief.relief == TextRelief::Engraved ? -relief.depth : relief.depth);
    surfaces.append(relief.surface);
    glBlendFunc(GL_ONE, GL_ONE);  // the variant writes the change the letters make to the surface
    drawQueuedInstances();
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    clipScene();
}

Rect Renderer::Impl::backingRect(Rect bounds) const {
    const float padding = kBackingPadding * uiScale;
    return {bounds.x - padding, bounds.y - 0.5f * padding, bounds.width + 2.0f * padding, bounds.height + padding};
}

void Renderer::Impl::drawText(const TextRun& run) {
    if (legibilityGuard) {
        const Rect bounds = text->textBounds(run);
        const Rect backing = backingRect(bounds);
        const gl::Program& p = legibilityProgram;
        glUseProgram(p.name());
        setRect(p, backing);
        glUniform1f(p.uniform("uCornerRadius"), 0.5f * backing.height);
        const WindowRect box = toWindow(bounds, 0.0f, size);
        glUniform4f(p.uniform("uTextBox"), static_cast<float>(box.x), static_cast<float>(box.y),
                    static_cast<float>(box.width), static_cast<float>(box.height));
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, backdrop.texture());
        glUniform1i(p.uniform("uBackdrop"), 0);
        glUniform3fv(p.uniform("uBackground"), 1, glm::value_ptr(background));
        const glm::vec3 textLinear = srgbToLinear(glm::vec3(run.color));
        glUniform1f(p.uniform("uTextLuminance"), 0.2126f * textLinear.r + 0.7152f * textLinear.g + 0.0722f * textLinear.b);
        glUniform1f(p.uniform("uTargetContrast"), kLegibilityContrast);
        glUniform1f(p.uniform("uOpacity"), run.opacity * run.color.a);
        glBindVertexArray(emptyVertexArray);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    text->drawGlyphs(run, viewport());
    glBindVertexArray(emptyVertexArray);
}

}  // namespace glint
