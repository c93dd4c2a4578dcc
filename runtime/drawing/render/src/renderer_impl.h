#pragma once
// Inside the renderer: the GL objects and the per-frame state that the frame (renderer.cpp), the scene's draws
// (scene_draws.cpp) and text (text_draws.cpp) share. Private to the render module.
#include <glint/Renderer.h>

#include "blur.h"
#include "bloom.h"
#include "command_bounds.h"
#include "environment_textures.h"
#include "frame_key.h"
#include "glass_captures.h"
#include "gl/gl.h"
#include "gl_context.h"
#include "gl_program.h"
#include "gl_target.h"
#include "image_cache.h"
#include "mesh_cache.h"
#include "post_pass.h"
#include "program_variants.h"
#include "surface_batch.h"
#include "text_renderer.h"
#include "widgets/draw_list.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace glint {

// Hidden, although nested in an exported class: its members are the renderer's internals, not API.
struct __attribute__((visibility("hidden"))) Renderer::Impl {
    using WindowRect = gl::WindowRect;

    RenderBackend& backend;
    gl::ContextMark context;
    std::optional<std::string> lostContext;  // set once the context was reset; the renderer never draws again
    ProgramVariants surfacePrograms = surfaceVariants();
    ProgramVariants modelPrograms = modelVariants();
    PostPass post;
    gl::Program shadowProgram, focusRingProgram, flatFillProgram, legibilityProgram, imageProgram, blurProgram, boxDownsampleProgram;
    std::unique_ptr<gl::Bloom> bloom;
    std::unique_ptr<TextRenderer> text;
    EnvironmentTextures environment;
    ImageCache images;
    MeshCache meshes;
    gl::ColorTarget scene, backdrop;
    // The blurs of the latest glass capture (GlassCaptures::Capture::blurs), each with targets of its own, kept
    // from frame to frame; what they gave, which the capture's glass reads.
    std::vector<std::unique_ptr<gl::BackdropBlur>> glassBlurs;
    std::vector<Result<gl::BlurredBackdrop>> capturedBlurs;
    int backdropCaptures = 0;      // taken for glass in the frame being drawn
    int lastBackdropCaptures = 0;  // in the last frame drawn, for Renderer::lastBackdropCaptures
    gl::ColorTarget reliefHeight, reliefScratch;  // allocated by the first relief text
    // The glass group being drawn: its member texture (glass_group_field.h), members and merge radius.
    GLuint groupMembers = 0;
    int groupMemberCount = 0;
    float groupMergeRadius = 0.0f;
    GLuint emptyVertexArray = 0;
    SurfaceBatch surfaces;       // the opaque surfaces not yet drawn
    unsigned batchFeatures = 0;  // the surface variant they are drawn with
    const gl::Program* surfaceProgram = nullptr;  // the variant in use, set by useSurfaceProgram
    std::set<std::string> reportedProblems;  // each reported once, not once per frame
    std::vector<std::string> overlayLines;
    GLuint overlayTexture = 0;
    PixelSize overlaySize;
    std::uint64_t overlayImageRevision = 0;  // counts setOverlayImage calls

    // The frame being drawn and the last one drawn without error. They trade places when a frame is drawn, so
    // that each frame is described into the storage of the one before the last.
    FrameKey nextFrame, lastFrame;
    bool lastFrameDrawn = false;    // lastFrame holds a frame drawn without error
    std::vector<Rect> lastReaches;  // its commands' redrawReaches
    // The part of the scene this frame draws again (renderIfChanged after a local change); none: all of it.
    std::optional<WindowRect> redrawn;
    float redrawnShare = 1.0f;  // of the last frame drawn, for Renderer::lastRedrawnShare

    // The clip of the command being drawn (the viewport of the scroll views it lies in); none: the whole frame.
    std::optional<WindowRect> commandClip;

    // Every draw into the scene goes through the scissor this sets: `within` (or everything), the command's clip
    // and the part of the frame drawn again. Passes that scissor their own targets call it again when they return
    // to the scene.
    void clipScene(std::optional<WindowRect> within = std::nullopt) {
        std::optional<WindowRect> clip = within;
        if (commandClip) clip = clip ? intersect(*clip, *commandClip) : *commandClip;
        if (redrawn) clip = clip ? intersect(*clip, *redrawn) : *redrawn;
        if (!clip) {
            glDisable(GL_SCISSOR_TEST);
            return;
        }
        glEnable(GL_SCISSOR_TEST);
        glScissor(clip->x, clip->y, clip->width, clip->height);
    }

    // Makes `clip` (UI pixels) the clip of what is drawn next. Opaque surfaces queued under another clip are
    // drawn first, since one instanced draw has one scissor.
    void useCommandClip(const std::optional<Rect>& clip) {
        const std::optional<WindowRect> next = clip ? std::optional(toWindow(*clip, 0.0f, size)) : std::nullopt;
        const auto same = [](const std::optional<WindowRect>& a, const std::optional<WindowRect>& b) {
            return a.has_value() == b.has_value() &&
                   (!a || (a->x == b->x && a->y == b->y && a->width == b->width && a->height == b->height));
        };
        if (same(next, commandClip)) return;
        flushSurfaces();
        commandClip = next;
        clipScene();
    }

    // render() and renderIfChanged(): the UI describes the frame (UiInternals::prepareFrame) into nextFrame, the
    // renderer adds the lighting's part and its own, and draws it unless only a changed frame is asked for and it
    // is the last one drawn.
    Result<bool> frame(Ui& ui, const Lighting& lighting, bool onlyIfChanged);

    // Draws nextFrame, lit by `maps` (the set its settings name), then keeps it as lastFrame; in parts over
    // lastFrame when `inParts` and only their draw lists differ.
    Result<bool> drawNextFrame(const EnvironmentMaps& maps, bool inParts);

    // Where a text run writes (command_bounds.h): its glyphs as drawn, with the backing the guard may add or the
    // walls of relief letters, and their antialiased edges.
    TextReach textReach(bool guard) const;

    // Draws the draw list into the scene, inside `redrawn` when set (the scene keeps the rest); `reaches` are the
    // commands' redrawReaches.
    void drawScene(const std::vector<DrawCommand>& commands, const std::vector<Rect>& reaches,
                   const std::vector<bool>& deferred);

    // Per frame.
    PixelSize size;
    glm::vec3 background{0.0f};
    glm::vec3 viewerPosition{0.0f};
    glm::mat3 lookupRotation{1.0f};
    bool legibilityGuard = true;
    float uiScale = 1.0f;  // FrameSettings::scale: the renderer's own sizes below are in UI units
    std::filesystem::path uiDirectory;

    explicit Impl(RenderBackend& b) : backend(b) {
        glGenVertexArrays(1, &emptyVertexArray);
    }
    ~Impl() {
        if (gl::objectsAbandoned()) return;
        glDeleteVertexArrays(1, &emptyVertexArray);
        glDeleteTextures(1, &overlayTexture);
        glDeleteTextures(1, &groupMembers);
    }

    void uploadOverlay(const Rgba8Image& image) {
        overlaySize = {image.width(), image.height()};
        if (image.width() == 0 || image.height() == 0) return;
        if (overlayTexture == 0) glGenTextures(1, &overlayTexture);
        const gl::UploadBinding binding(overlayTexture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image.width(), image.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
        gl::setClampedSampling(GL_NEAREST, GL_NEAREST);
    }

    void drawOverlayImage() {
        if (overlaySize.width == 0 || overlaySize.height == 0) return;
        const gl::Program& p = imageProgram;
        glUseProgram(p.name());
        setRect(p, {0.0f, static_cast<float>(size.height - overlaySize.height), static_cast<float>(overlaySize.width),
                    static_cast<float>(overlaySize.height)});
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, overlayTexture);
        glUniform1i(p.uniform("uImage"), 0);
        glUniform1f(p.uniform("uOpacity"), 1.0f);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }

    // Makes the backend's context current and checks that it is still the one this renderer's objects live in.
    Result<bool> useContext() {
        if (lostContext) return Error{*lostContext};
        if (!backend.makeCurrent()) return Error{backend.makeCurrentError()};
        if (std::optional<gl::ContextMark::Problem> problem = context.problem()) {
            std::string message = "the renderer's GL context (" + backend.description() + ") " + problem->what +
                                  "; a context that went takes the renderer's GL objects with it: create a new "
                                  "Renderer over the current context";
            if (problem->permanent) lostContext = message;
            return Error{std::move(message)};
        }
        return true;
    }

    void reportOnce(const std::string& problem) {
        if (reportedProblems.insert(problem).second) std::fprintf(stderr, "glint: %s\n", problem.c_str());
    }

    glm::vec2 viewport() const { return {static_cast<float>(size.width), static_cast<float>(size.height)}; }

    void bindEnvironment(const gl::Program& program);

    // The SurfaceMaterial struct of shading.glsl.
    static void setMaterial(const gl::Program& p, const Material& m);

    // The quad of quad.vert.glsl over `rect`.
    void setRect(const gl::Program& program, Rect rect);

    // Copies what has been drawn under `regions` into the backdrop target.
    void copyToBackdrop(const std::vector<WindowRect>& regions);

    // Takes the capture of what is behind glass that `capture`'s glass reads: a copy for clear glass and a blur
    // per sigma, over the regions its glass reads (glass_captures.h).
    void captureGlassBackdrop(const GlassCaptures::Capture& capture);

    // Queues an opaque surface without detail maps. Surfaces of another variant than the queue's are drawn in a
    // batch of their own, after the queue, so the order of the draw list stays.
    void queueSurface(const LitSurface& s);

    // Draws the queued opaque surfaces as one instanced draw, in the order they were queued.
    void flushSurfaces();

    // With the surface program set up: one instanced draw of the queue, then an empty queue.
    void drawQueuedInstances();

    // Makes the surface variant with `features` current (surfaceProgram) with the frame's uniforms; a variant
    // that does not compile is reported once and its surfaces are not drawn.
    bool useSurfaceProgram(unsigned features);

    static bool hasDetailMaps(const Material& m) {
        return !m.bumpMapPath.empty() || !m.normalMapPath.empty() || !m.glossMapPath.empty();
    }

    // A material's detail maps as textures; a map that cannot be read is reported once and left off.
    struct DetailMaps {
        GLuint bump = 0, normal = 0, gloss = 0;
        std::optional<PixelSize> size;  // of the first map, which sets the scale of all three
        unsigned features = 0;
    };
    DetailMaps loadDetailMaps(const Material& m);

    // With the variant for `maps.features` in use: binds the maps and their uniforms.
    void bindDetailMaps(const DetailMaps& maps, const Material& m);

    // A surface with bump, normal or gloss maps: drawn alone, its maps bound.
    void drawDetailedSurface(const LitSurface& s);

    // Glass reads what was behind it from blur `blur` of the latest capture (captureGlassBackdrop), and is
    // drawn on its own. `shapeFeatures` (kSurfaceGlassGroup) draws a group's merged shape over `s`, its bounds
    // (glass_group_draws.cpp).
    void drawGlass(const LitSurface& s, int blur, unsigned shapeFeatures = 0);

    // A glass group: its members' shapes merged into one surface, glass reading blur `blur` as drawGlass does or
    // (reduced transparency) opaque, drawn alone over the group's bounds with the member texture bound
    // (glass_group_draws.cpp).
    void drawGlassGroup(const GlassGroupDraw& group, int blur);
    // Binds the group being drawn to the surface program in use.
    void bindGroupMembers();

    void drawShadow(const LiftShadow& shadow);

    void drawFocusRing(const FocusRing& ring);

    void drawFlatFill(const FlatFill& fill);

    // Text runs drawn together, in order, behind one capture of what is beneath them all. Relief text is part of
    // its surface and needs no legibility backing.
    void drawTextRuns(const std::vector<const TextRun*>& runs);

    // Engraved or embossed text: the glyph coverage, blurred into rounded walls, becomes a height field in
    // reliefHeight (window coordinates); over the letters, the surface beneath is shaded again with its normal
    // tilted by that field's slope and the change from the surface as first drawn is added (widget.frag.glsl), so
    // the letters take light through the surface's own material.
    void drawReliefText(const TextRun& run);

    // Draws the run's glyph coverage into reliefHeight and blurs it by `sigma`, then binds the scene again; the
    // window rectangle the field reaches, or none when the targets are incomplete or the run is out of the frame.
    std::optional<WindowRect> blurGlyphCoverage(const TextRun& run, float sigma);

    // The pixels a guarded run's backing may cover: its text box and the blur's reach around it.
    Rect backingRect(const TextRun& run) const;

    // A guarded run (isGuarded) takes the tone or the backing legibility.glsl decides on; the backdrop must already
    // hold what is beneath it (drawTextRuns captures it).
    void drawText(const TextRun& run);

    void drawImage(const ImageQuad& image);

    // The model fills its widget's rectangle: a perspective camera on +z frames the mesh's bounding sphere.
    void drawModel(const ModelDraw& model);

    Result<bool> ensureTargets() {
        const bool complete = scene.ensure(size, true) && backdrop.ensure(size);
        if (!complete) return Error{"the RGBA16F render targets are incomplete on " + backend.description()};
        return true;
    }
};

}  // namespace glint
