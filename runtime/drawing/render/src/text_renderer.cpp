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

TextRenderer::Placed TextRenderer::place(const TextRun& run) {
    Placed placed;
    const int pixelSize = static_cast<int>(std::lround(run.fontSize));
    placed.shaped = fonts_->shapeFitting(run.text, pixelSize, run.box.width);
    const float lineHeight = placed.shaped.ascent + placed.shaped.descent;
    // Whole pixels keep the glyphs as crisp as FreeType rasterised them.
    placed.baselineY = std::round(run.box.y + 0.5f * (run.box.height - lineHeight) + placed.shaped.ascent);
    const float free = run.box.width - placed.shaped.width;
    placed.originX = std::round(run.box.x + (run.alignment == Alignment::Center ? 0.5f * free
                                             : run.alignment == Alignment::End  ? free
                                                                                 : 0.0f));
    return placed;
}

Rect TextRenderer::textBounds(const TextRun& run) {
    const Placed placed = place(run);
    return {placed.originX, placed.baselineY - placed.shaped.ascent, placed.shaped.width,
            placed.shaped.ascent + placed.shaped.descent};
}

Rect TextRenderer::inkBounds(const TextRun& run) {
    const Placed placed = place(run);
    float x0 = placed.originX, y0 = placed.baselineY - placed.shaped.ascent;
    float x1 = x0 + placed.shaped.width, y1 = placed.baselineY + placed.shaped.descent;
    for (const ShapedGlyph& g : placed.shaped.glyphs) {
        const AtlasGlyph a = fonts_->glyph(g.glyphIndex, placed.shaped.pixelSize);
        if (a.width == 0 || a.height == 0) continue;
        const float gx = placed.originX + std::round(g.x) + static_cast<float>(a.bearingX);
        const float gy = placed.baselineY + std::round(g.y) - static_cast<float>(a.bearingY);
        x0 = std::min(x0, gx), y0 = std::min(y0, gy);
        x1 = std::max(x1, gx + static_cast<float>(a.width)), y1 = std::max(y1, gy + static_cast<float>(a.height));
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

void TextRenderer::drawGlyphs(const TextRun& run, glm::vec2 viewportSize) {
    const Placed placed = place(run);
    std::vector<float> vertices;
    vertices.reserve(placed.shaped.glyphs.size() * 24);
    for (const ShapedGlyph& g : placed.shaped.glyphs) {
        const AtlasGlyph a = fonts_->glyph(g.glyphIndex, placed.shaped.pixelSize);
        if (a.width == 0 || a.height == 0) continue;
        const float x0 = placed.originX + std::round(g.x) + static_cast<float>(a.bearingX);
        const float y0 = placed.baselineY + std::round(g.y) - static_cast<float>(a.bearingY);
        const float x1 = x0 + static_cast<float>(a.width), y1 = y0 + static_cast<float>(a.height);
        const float u0 = static_cast<float>(a.x), v0 = static_cast<float>(a.y);
        const float u1 = u0 + static_cast<float>(a.width), v1 = v0 + static_cast<float>(a.height);
        const float quad[24] = {x0, y0, u0, v0, x1, y0, u1, v0, x0, y1, u0, v1,
                                x1, y0, u1, v0, x1, y1, u1, v1, x0, y1, u0, v1};
        vertices.insert(vertices.end(), std::begin(quad), std::end(quad));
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
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size() / 4));
    glBindVertexArray(0);
}

}  // namespace glint
