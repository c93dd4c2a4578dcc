#pragma once
// Draws shaped text from the font library's glyph atlas, behind a legibility backing when needed.
#include "gl/gl.h"
#include "gl_program.h"
#include "text/font_library.h"
#include "text/paragraph.h"
#include "widgets/draw_list.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <memory>
#include <vector>

namespace glint {

// What the glyphs' vertex shader measures the guard's contrast with (legibility.glsl).
struct GlyphTone {
    GLuint backdrop = 0;     // the frame so far, premultiplied, alpha = coverage
    glm::vec4 textBox{0.0f}; // window pixels, y up
    glm::vec3 background{0.0f};  // linear: what shows where nothing was drawn
    float targetContrast = 4.5f;
};

class TextRenderer {
public:
    TextRenderer(std::shared_ptr<FontLibrary> fonts, gl::Program glyphProgram);
    ~TextRenderer();
    TextRenderer(const TextRenderer&) = delete;
    TextRenderer& operator=(const TextRenderer&) = delete;

    // Where the run's glyphs will go: the box of the shaped, ellipsised lines in UI pixels (the font's ascent and
    // descent by the advance, over every line).
    Rect textBounds(const TextRun& run);
    // Every pixel drawGlyphs may write: the box and each glyph's quad as drawn, which a bearing, an overhang or a
    // stacked accent can take past the box.
    Rect inkBounds(const TextRun& run);
    // Draws the glyphs of `run` into the bound framebuffer (premultiplied blending must be on); with a `tone`, in
    // the colour the legibility guard moves the run's to against what the backdrop holds beneath it.
    void drawGlyphs(const TextRun& run, glm::vec2 viewportSize, const std::optional<GlyphTone>& tone = std::nullopt);

    // A line of the run where it is drawn: its glyphs from the pen at originX on the baseline, UI pixels.
    struct PlacedLine {
        ShapedText shaped;
        float originX = 0, baselineY = 0;
    };

private:
    std::vector<PlacedLine> place(const TextRun& run);
    void uploadAtlas();

    std::shared_ptr<FontLibrary> fonts_;
    gl::Program program_;
    GLuint atlasTexture_ = 0;
    std::uint64_t uploadedVersion_ = ~std::uint64_t{0};
    int uploadedHeight_ = 0;
    GLuint vertexArray_ = 0;
    GLuint vertexBuffer_ = 0;
};

}  // namespace glint
