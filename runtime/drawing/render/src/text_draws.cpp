// Text in the scene: runs drawn behind one shared capture of what is beneath them, the legibility guard's backing,
// and engraved or embossed letters shaded through the surface beneath them.
#include "renderer_impl.h"

#include <glint/Color.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace glint {
namespace {

constexpr float kLegibilityContrast = 4.5f;  // WCAG 2 AA for body text

// The rows a run's letters are cut to: its box's top to bottom (a label's frame, which a fixed height may make
// shorter than the lines), so that they are not drawn over what lies above or below. Across, a line fits the box
// itself (its ellipsis, or its wrapping). The legibility guard's shadow behind the letters is not cut.
gl::WindowRect letterRows(const TextRun& run, PixelSize size) {
    constexpr float kEverywhere = 1e6f;
    return toWindow({-kEverywhere, run.box.y, 2.0f * kEverywhere, run.box.height}, 0.0f, size);
}

}  // namespace

TextReach Renderer::Impl::textReach(bool guard) const {
    return [this, guard](const TextRun& run) {
        Rect reach = text->inkBounds(run);
        float grow = 2.0f;
        if (run.relief) grow += 3.0f * std::max(kReliefMinimumWallSigma, kReliefWallPerFontPixel * run.fontSize) + 2.0f;
        else if (isGuarded(run, guard)) reach = unite(reach, backingRect(run));
        return Rect{reach.x - grow, reach.y - grow, reach.width + 2.0f * grow, reach.height + 2.0f * grow};
    };
}

void Renderer::Impl::drawTextRuns(const std::vector<const TextRun*>& runs) {
    std::vector<const TextRun*> flat, guarded;
    for (const TextRun* run : runs) {
        if (run->relief) {
            useCommandClip(run->clip);
            drawReliefText(*run);
            continue;
        }
        flat.push_back(run);
        if (isGuarded(*run, legibilityGuard)) guarded.push_back(run);
    }
    if (flat.empty()) return;
    if (!guarded.empty()) {
        Rect covered = backingRect(*guarded.front());
        for (const TextRun* run : guarded) covered = unite(covered, backingRect(*run));
        copyToBackdrop({toWindow(covered, 1.0f, size)});
        scene.bind();
    }
    for (const TextRun* run : flat) {
        useCommandClip(run->clip);  // deferred runs of several scroll views share the capture
        drawText(*run);
    }
}

std::optional<gl::WindowRect> Renderer::Impl::blurGlyphCoverage(const TextRun& run, float sigma) {
    if (!reliefHeight.ensure(size) || !reliefScratch.ensure(size)) {
        reportOnce("the RGBA16F relief text targets are incomplete on " + backend.description());
        return std::nullopt;
    }
    const Rect bounds = text->textBounds(run);
    // The blur reads 3 sigma beyond what it writes: clear twice as far as the field reaches.
    const float reach = 3.0f * sigma + 2.0f;
    const gl::WindowRect field = toWindow(bounds, reach, size), cleared = toWindow(bounds, 2.0f * reach, size);
    if (field.width <= 0 || field.height <= 0) return std::nullopt;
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
    return field;
}

void Renderer::Impl::drawReliefText(const TextRun& run) {
    const TextReliefDraw& relief = *run.relief;
    const float sigma = std::max(kReliefMinimumWallSigma, kReliefWallPerFontPixel * run.fontSize);
    const std::optional<gl::WindowRect> field = blurGlyphCoverage(run, sigma);
    if (!field) {
        clipScene();
        return;
    }
    clipScene(intersect(*field, letterRows(run, size)));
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

Rect Renderer::Impl::backingRect(const TextRun& run) const {
    const Rect bounds = text->textBounds(run);
    const float reach = legibilityHaloReach(run);
    return {bounds.x - reach, bounds.y - reach, bounds.width + 2.0f * reach, bounds.height + 2.0f * reach};
}

void Renderer::Impl::drawText(const TextRun& run) {
    if (!isGuarded(run, legibilityGuard)) {
        clipScene(letterRows(run, size));
        text->drawGlyphs(run, viewport());
        glBindVertexArray(emptyVertexArray);
        clipScene();
        return;
    }
    const gl::WindowRect box = toWindow(text->textBounds(run), 0.0f, size);
    const glm::vec4 textBox{static_cast<float>(box.x), static_cast<float>(box.y), static_cast<float>(box.width),
                            static_cast<float>(box.height)};
    const glm::vec3 textLinear = srgbToLinear(glm::vec3(run.color));
    // The backing: the glyphs' coverage blurred, drawn where the measurement finds the tone alone falls short.
    if (blurGlyphCoverage(run, kLegibilityHaloPerFontPixel * run.fontSize)) {
        clipScene();
        const gl::Program& p = legibilityProgram;
        glUseProgram(p.name());
        setRect(p, backingRect(run));
        glUniform4fv(p.uniform("uTextBox"), 1, glm::value_ptr(textBox));
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, backdrop.texture());
        glUniform1i(p.uniform("uBackdrop"), 0);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, reliefHeight.texture());
        glUniform1i(p.uniform("uGlyphField"), 1);
        glUniform2f(p.uniform("uFieldSize"), static_cast<float>(size.width), static_cast<float>(size.height));
        glUniform3fv(p.uniform("uBackground"), 1, glm::value_ptr(background));
        glUniform3fv(p.uniform("uTextColor"), 1, glm::value_ptr(textLinear));
        glUniform1f(p.uniform("uTargetContrast"), kLegibilityContrast);
        glUniform1f(p.uniform("uOpacity"), run.opacity * run.color.a);
        glBindVertexArray(emptyVertexArray);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glActiveTexture(GL_TEXTURE0);
    }
    clipScene(letterRows(run, size));
    text->drawGlyphs(run, viewport(), GlyphTone{backdrop.texture(), textBox, background, kLegibilityContrast});
    glBindVertexArray(emptyVertexArray);
    clipScene();
}

}  // namespace glint
