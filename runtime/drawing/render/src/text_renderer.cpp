#include "text_renderer.h"

#include "gl_context.h"

#include <glint/Color.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace glint {

TextRenderer::TextRenderer(std::shared_ptr<FontLibrary> fonts, gl::Program glyphProgram)
    : fonts_(std::move(fonts)), program_(std::move(glyphProgram)) {
    glGenTextures(1, &atlasTexture_);
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &vertexBuffer_);
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), reinterpret_cast<void*>(2 * sizeof(float)));
    glBindVertexArray(0);
}

TextRenderer::~TextRenderer() {
    if (gl::objectsAbandoned()) return;
    glDeleteTextures(1, &atlasTexture_);
    glDeleteBuffers(1, &vertexBuffer_);
    glDeleteVertexArrays(1, &vertexArray_);
}

std::vector<TextRenderer::PlacedLine> TextRenderer::place(const TextRun& run) {
    const ParagraphStyle style{static_cast<int>(std::lround(run.fontSize)), run.weight, run.maxLines, run.lineHeight};
    Paragraph paragraph = setParagraph(*fonts_, run.text, run.box.width, style);
    // The lines are centred in the box as a block; each sits in its line advance as a single line sits in the
    // font's own height. Whole pixels keep the glyphs as crisp as FreeType rasterised them.
    const float lineHeight = paragraph.ascent + paragraph.descent;
    const float top = run.box.y + 0.5f * (run.box.height - paragraph.height());
    std::vector<PlacedLine> placed;
    for (std::size_t i = 0; i < paragraph.lines.size(); ++i) {
        PlacedLine line{std::move(paragraph.lines[i].shaped)};
        const float slot = top + static_cast<float>(i) * paragraph.lineAdvance;
        line.baselineY = std::round(slot + 0.5f * (paragraph.lineAdvance - lineHeight) + paragraph.ascent);
        const float free = run.box.width - line.shaped.width;
        line.originX = std::round(run.box.x + (run.alignment == Alignment::Center ? 0.5f * free
                                               : run.alignment == Alignment::End  ? free
                                                                                   : 0.0f));
        placed.push_back(std::move(line));
    }
    return placed;
}

namespace {

// The box of the placed lines: each line's advance by the font's ascent and descent.
Rect linesBox(const std::vector<TextRenderer::PlacedLine>& lines, const TextRun& run) {
    if (lines.empty()) return {run.box.x, run.box.y, 0.0f, 0.0f};
    float x0 = lines.front().originX, y0 = lines.front().baselineY - lines.front().shaped.ascent;
    float x1 = x0, y1 = y0;
    for (const TextRenderer::PlacedLine& line : lines) {
        x0 = std::min(x0, line.originX), y0 = std::min(y0, line.baselineY - line.shaped.ascent);
        x1 = std::max(x1, line.originX + line.shaped.width), y1 = std::max(y1, line.baselineY + line.shaped.descent);
    }
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

Rect TextRenderer::textBounds(const TextRun& run) { return linesBox(place(run), run); }

Rect TextRenderer::inkBounds(const TextRun& run) {
    const std::vector<PlacedLine> lines = place(run);
    const Rect box = linesBox(lines, run);
    float x0 = box.x, y0 = box.y, x1 = box.x + box.width, y1 = box.y + box.height;
    for (const PlacedLine& line : lines) {
        for (const ShapedGlyph& g : line.shaped.glyphs) {
            const AtlasGlyph a = fonts_->glyph(g.glyphIndex, line.shaped.pixelSize, line.shaped.weight);
            if (a.width == 0 || a.height == 0) continue;
            const float gx = line.originX + std::round(g.x) + static_cast<float>(a.bearingX);
            const float gy = line.baselineY + std::round(g.y) - static_cast<float>(a.bearingY);
            x0 = std::min(x0, gx), y0 = std::min(y0, gy);
            x1 = std::max(x1, gx + static_cast<float>(a.width)), y1 = std::max(y1, gy + static_cast<float>(a.height));
        }
    }
    return {x0, y0, x1 - x0, y1 - y0};
}

void TextRenderer::uploadAtlas() {
    if (fonts_->atlasVersion() == uploadedVersion_) return;
    const Image<std::uint8_t>& atlas = fonts_->atlas();
    const gl::UploadBinding binding(atlasTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width(), atlas.height(), 0, GL_RED, GL_UNSIGNED_BYTE, atlas.data());
    gl::setClampedSampling(GL_LINEAR, GL_LINEAR);
    uploadedVersion_ = fonts_->atlasVersion();
    uploadedHeight_ = atlas.height();
}

void TextRenderer::drawGlyphs(const TextRun& run, glm::vec2 viewportSize, const std::optional<GlyphTone>& tone) {
    std::vector<float> vertices;
    for (const PlacedLine& line : place(run)) {
        for (const ShapedGlyph& g : line.shaped.glyphs) {
            const AtlasGlyph a = fonts_->glyph(g.glyphIndex, line.shaped.pixelSize, line.shaped.weight);
            if (a.width == 0 || a.height == 0) continue;
            const float x0 = line.originX + std::round(g.x) + static_cast<float>(a.bearingX);
            const float y0 = line.baselineY + std::round(g.y) - static_cast<float>(a.bearingY);
            const float x1 = x0 + static_cast<float>(a.width), y1 = y0 + static_cast<float>(a.height);
            const float u0 = static_cast<float>(a.x), v0 = static_cast<float>(a.y);
            const float u1 = u0 + static_cast<float>(a.width), v1 = v0 + static_cast<float>(a.height);
            const float quad[24] = {x0, y0, u0, v0, x1, y0, u1, v0, x0, y1, u0, v1,
                                    x1, y0, u1, v0, x1, y1, u1, v1, x0, y1, u0, v1};
            vertices.insert(vertices.end(), std::begin(quad), std::end(quad));
        }
    }
    if (vertices.empty()) return;
    uploadAtlas();

    glUseProgram(program_.name());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlasTexture_);
    glUniform1i(program_.uniform("uAtlas"), 0);
    glUniform2f(program_.uniform("uViewportSize"), viewportSize.x, viewportSize.y);
    glUniform2f(program_.uniform("uAtlasSize"), static_cast<float>(fonts_->atlas().width()),
                static_cast<float>(uploadedHeight_));
    const glm::vec3 linear = srgbToLinear(glm::vec3(run.color));
    glUniform4f(program_.uniform("uColor"), linear.r, linear.g, linear.b, run.color.a * run.opacity);
    glUniform1f(program_.uniform("uTargetContrast"), tone ? tone->targetContrast : 0.0f);
    if (tone) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, tone->backdrop);
        glUniform1i(program_.uniform("uBackdrop"), 1);
        glUniform4f(program_.uniform("uTextBox"), tone->textBox.x, tone->textBox.y, tone->textBox.z, tone->textBox.w);
        glUniform3f(program_.uniform("uBackground"), tone->background.r, tone->background.g, tone->background.b);
        glActiveTexture(GL_TEXTURE0);
    }
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size() / 4));
    glBindVertexArray(0);
}

}  // namespace glint
