// The frame: an HDR scene pass over the draw list (lit surfaces, glass, text, images), bloom, then the post
// pass into the backend's framebuffer. See docs/architecture.md.
#include <glint/Renderer.h>

#include <glint/Color.h>

#include "render/bloom.h"
#include "render/blur.h"
#include "render/command_bounds.h"
#include "render/environment_textures.h"
#include "render/frame_key.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gl_program.h"
#include "render/gl_target.h"
#include "render/image_cache.h"
#include "render/mesh_cache.h"
#include "render/model_view.h"
#include "render/post_pass.h"
#include "render/program_variants.h"
#include "render/rect_merge.h"
#include "render/surface_batch.h"
#include "render/text_renderer.h"
#include "widgets/draw_list.h"
#include "widgets/layout.h"
#include "widgets/ui_tree.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>

namespace glint {
namespace {

constexpr float kLegibilityContrast = 4.5f;  // WCAG 2 AA for body text

using gl::WindowRect;

}  // namespace

// Hidden, although nested in an exported class: its members are the renderer's internals, not API.
struct __attribute__((visibility("hidden"))) Renderer::Impl {
    RenderBackend& backend;
    gl::ContextMark context;
    std::optional<std::string> lostContext;  // set once the context was reset; the renderer never draws again
    ProgramVariants surfacePrograms = surfaceVariants();
    ProgramVariants modelPrograms = modelVariants();
    PostPass post;
    gl::Program shadowProgram, focusRingProgram, legibilityProgram, imageProgram, blurProgram, boxDownsampleProgram;
    std::unique_ptr<gl::Bloom> bloom;
    std::unique_ptr<TextRenderer> text;
    EnvironmentTextures environment;
    ImageCache images;
    MeshCache meshes;
    gl::ColorTarget scene, backdrop;
    gl::BackdropBlur glassBlur;
    gl::ColorTarget reliefHeight, reliefScratch;  // allocated by the first relief text
    GLuint emptyVertexArray = 0;
    SurfaceBatch surfaces;       // the opaque surfaces not yet drawn
    unsigned batchFeatures = 0;  // the surface variant they are drawn with
    const gl::Program* surfaceProgram = nullptr;  // the variant in use, set by useSurfaceProgram
    std::set<std::string> reportedProblems;  // each reported once, not once per frame
    std::vector<std::string> overlayLines;
    GLuint overlayTexture = 0;
    PixelSize overlaySize;
    std::uint64_t overlayImageRevision = 0;  // counts setOverlayImage calls

    std::optional<FrameKey> lastFrame;  // the last frame drawn without error
    std::vector<Rect> lastReaches;      // its commands' redrawReaches
    // The part of the scene this frame draws again (renderIfChanged after a local change); none: all of it.
    std::optional<WindowRect> redrawn;
    float redrawnShare = 1.0f;  // of the last frame drawn, for Renderer::lastRedrawnShare

    // Every draw into the scene goes through the scissor this sets: `within` (or everything) and the part of the
    // frame drawn again. Passes that scissor their own targets call it again when they return to the scene.
    void clipScene(std::optional<WindowRect> within = std::nullopt) {
        std::optional<WindowRect> clip = within;
        if (redrawn) clip = clip ? intersect(*clip, *redrawn) : *redrawn;
        if (!clip) {
            glDisable(GL_SCISSOR_TEST);
            return;
        }
        glEnable(GL_SCISSOR_TEST);
        glScissor(clip->x, clip->y, clip->width, clip->height);
    }

    // render() and renderIfChanged(): lays out, collects the draw list and draws it.
    Result<bool> frame(Ui& ui, const Lighting& lighting, bool onlyIfChanged);

    // Where a text run writes (command_bounds.h): its glyphs as drawn, with the backing the guard may add or the
    // walls of relief letters, and their antialiased edges.
    TextReach textReach(bool guard) const {
        return [this, guard](const TextRun& run) {
            Rect reach = text->inkBounds(run);
            float grow = 2.0f;
            if (run.relief) grow += 3.0f * std::max(kReliefMinimumWallSigma, kReliefWallPerFontPixel * run.fontSize) + 2.0f;
            else if (guard) reach = unite(reach, backingRect(text->textBounds(run)));
            return Rect{reach.x - grow, reach.y - grow, reach.width + 2.0f * grow, reach.height + 2.0f * grow};
        };
    }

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
    std::filesystem::path uiDirectory;

    explicit Impl(RenderBackend& b) : backend(b) {
        glGenVertexArrays(1, &emptyVertexArray);
    }
    ~Impl() {
        if (gl::objectsAbandoned()) return;
        glDeleteVertexArrays(1, &emptyVertexArray);
        glDeleteTextures(1, &overlayTexture);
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
        if (!backend.makeCurrent()) return Error{"cannot make the " + backend.description() + " context current"};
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

    void bindEnvironment(const gl::Program& program) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, environment.specular());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, environment.diffuse());
        glUniform1i(program.uniform("uSpecularMap"), 0);
        glUniform1i(program.uniform("uDiffuseMap"), 1);
        glUniform1f(program.uniform("uSpecularMaxLevel"), environment.specularMaxLevel());
        glUniformMatrix3fv(program.uniform("uLookupRotation"), 1, GL_FALSE, glm::value_ptr(lookupRotation));
    }

    // The SurfaceMaterial struct of shading.glsl.
    static void setMaterial(const gl::Program& p, const Material& m) {
        glUniform3fv(p.uniform("uMaterial.albedo"), 1, glm::value_ptr(m.albedo));
        glUniform3fv(p.uniform("uMaterial.specularColor"), 1, glm::value_ptr(m.specularColor));
        glUniform1f(p.uniform("uMaterial.roughness"), m.roughness);
        glUniform1f(p.uniform("uMaterial.attDiffuse"), m.attDiffuse);
        glUniform1f(p.uniform("uMaterial.attReflection"), m.attReflection);
        glUniform1f(p.uniform("uMaterial.anisotropy"), m.anisotropy);
        glUniform2f(p.uniform("uMaterial.brushDirection"), std::cos(glm::radians(m.brushAngleDegrees)),
                    std::sin(glm::radians(m.brushAngleDegrees)));
    }

    // The quad of quad.vert.glsl over `rect`.
    void setRect(const gl::Program& program, Rect rect) {
        glUniform4f(program.uniform("uRect"), rect.x, rect.y, rect.width, rect.height);
        glUniform2f(program.uniform("uViewportSize"), viewport().x, viewport().y);
        glUniform2f(program.uniform("uHalfSize"), 0.5f * rect.width, 0.5f * rect.height);
    }

    // Copies what has been drawn under `region` (UI pixels, grown by `margin`) into the backdrop target.
    WindowRect captureBackdrop(Rect region, float margin) {
        const WindowRect w = toWindow(region, margin, size);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, scene.framebuffer());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, backdrop.framebuffer());
        glBlitFramebuffer(w.x, w.y, w.x + w.width, w.y + w.height, w.x, w.y, w.x + w.width, w.y + w.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        return w;
    }

    // Queues an opaque surface without detail maps. Surfaces of another variant than the queue's are drawn in a
    // batch of their own, after the queue, so the order of the draw list stays.
    void queueSurface(const LitSurface& s) {
        const unsigned features = shadingFeatures(s.material);
        if (features != batchFeatures) flushSurfaces();
        batchFeatures = features;
        surfaces.append(s);
    }

    // Draws the queued opaque surfaces as one instanced draw, in the order they were queued.
    void flushSurfaces() {
        if (surfaces.empty()) return;
        if (useSurfaceProgram(batchFeatures)) drawQueuedInstances();
        surfaces.clear();
    }

    // With the surface program set up: one instanced draw of the queue, then an empty queue.
    void drawQueuedInstances() {
        surfaces.draw();
        glBindVertexArray(emptyVertexArray);
    }

    // Makes the surface variant with `features` current (surfaceProgram) with the frame's uniforms; a variant
    // that does not compile is reported once and its surfaces are not drawn.
    bool useSurfaceProgram(unsigned features) {
        Result<const gl::Program*> program = surfacePrograms.get(features);
        if (!program) {
            reportOnce(program.error());
            return false;
        }
        surfaceProgram = program.value();
        const gl::Program& p = *surfaceProgram;
        glUseProgram(p.name());
        bindEnvironment(p);
        glUniform2f(p.uniform("uViewportSize"), viewport().x, viewport().y);
        glUniform3fv(p.uniform("uViewerPosition"), 1, glm::value_ptr(viewerPosition));
        return true;
    }

    static bool hasDetailMaps(const Material& m) {
        return !m.bumpMapPath.empty() || !m.normalMapPath.empty() || !m.glossMapPath.empty();
    }

    // A material's detail maps as textures; a map that cannot be read is reported once and left off.
    struct DetailMaps {
        GLuint bump = 0, normal = 0, gloss = 0;
        std::optional<PixelSize> size;  // of the first map, which sets the scale of all three
        unsigned features = 0;
    };
    DetailMaps loadDetailMaps(const Material& m) {
        DetailMaps maps;
        const auto load = [this, &maps](const std::string& path, GLuint& texture, SurfaceFeature feature) {
            if (path.empty()) return;
            Result<GLuint> loaded = images.texture(path, ImageEncoding::Linear);
            if (!loaded) {
                reportOnce(loaded.error());
                return;
            }
            texture = loaded.value();
            maps.features |= feature;
            if (!maps.size) {
                if (Result<PixelSize> mapSize = images.size(path, ImageEncoding::Linear)) maps.size = mapSize.value();
            }
        };
        load(m.bumpMapPath, maps.bump, kSurfaceBumpMap);
        load(m.normalMapPath, maps.normal, kSurfaceNormalMap);
        load(m.glossMapPath, maps.gloss, kSurfaceGlossMap);
        if (m.parallax && (maps.features & kSurfaceBumpMap)) maps.features |= kSurfaceParallax;
        return maps;
    }

    // With the variant for `maps.features` in use: binds the maps and their uniforms.
    void bindDetailMaps(const DetailMaps& maps, const Material& m) {
        const gl::Program& p = *surfaceProgram;
        const auto bind = [&p](GLuint texture, const char* sampler, GLenum unit, int unitIndex) {
            if (texture == 0) return;
            glActiveTexture(unit);
            glBindTexture(GL_TEXTURE_2D, texture);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
            glUniform1i(p.uniform(sampler), unitIndex);
        };
        bind(maps.bump, "uBumpMap", GL_TEXTURE3, 3);
        bind(maps.normal, "uNormalMap", GL_TEXTURE4, 4);
        bind(maps.gloss, "uGlossMap", GL_TEXTURE5, 5);
        if (maps.size) {
            glUniform2f(p.uniform("uBumpTexel"), 1.0f / static_cast<float>(maps.size->width),
                        1.0f / static_cast<float>(maps.size->height));
        }
        glUniform1f(p.uniform("uBumpDepth"), m.bumpDepth);
    }

    // A surface with bump, normal or gloss maps: drawn alone, its maps bound.
    void drawDetailedSurface(const LitSurface& s) {
        flushSurfaces();
        const DetailMaps maps = loadDetailMaps(s.material);
        if (!useSurfaceProgram(shadingFeatures(s.material) | maps.features)) return;
        bindDetailMaps(maps, s.material);
        surfaces.append(s);
        drawQueuedInstances();
    }

    // Glass needs what is behind it in the backdrop, so it is drawn on its own once everything before it is.
    void drawGlass(const LitSurface& s) {
        flushSurfaces();
        const Material& m = s.material;
        const float sigma = m.frost * kFrostBlurPixels;
        const float margin = 3.0f * sigma + kGlassThicknessPixels + 2.0f;
        // A blur reads the scene itself, drawing into targets of its own; clear glass reads a copy of what is
        // behind it, since a draw cannot read the target it draws into.
        const bool clear = gl::BackdropBlur::reductionFor(sigma) == 1;
        const WindowRect w = clear ? captureBackdrop(s.rect, margin) : toWindow(s.rect, margin, size);
        Result<gl::BlurredBackdrop> behind =
            glassBlur.blur(clear ? backdrop : scene, w, sigma, boxDownsampleProgram, blurProgram);
        scene.bind();
        clipScene();
        if (!behind) {
            reportOnce(behind.error() + " on " + backend.description());
            return;
        }
        if (!useSurfaceProgram(kSurfaceGlass)) return;
        const gl::Program& p = *surfaceProgram;
        glUniform1f(p.uniform("uTransmission"), m.transmission);
        glUniform1f(p.uniform("uIndexOfRefraction"), m.indexOfRefraction);
        glUniform1f(p.uniform("uFrost"), m.frost);
        glUniform3fv(p.uniform("uTransmissionTint"), 1, glm::value_ptr(m.transmissionTint));
        glUniform1f(p.uniform("uGlassThickness"), kGlassThicknessPixels);
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D, behind.value().texture);
        glUniform1i(p.uniform("uBackdrop"), 2);
        glUniform2fv(p.uniform("uBackdropUvPerPixel"), 1, glm::value_ptr(behind.value().uvPerPixel));
        surfaces.append(s);
        drawQueuedInstances();
    }

    void drawShadow(const LiftShadow& shadow) {
        const float grow = 1.5f * shadow.lift + 1.0f;
        const Rect quad{shadow.rect.x - grow, shadow.rect.y - grow, shadow.rect.width + 2.0f * grow,
                        shadow.rect.height + 2.0f * grow};
        const gl::Program& p = shadowProgram;
        glUseProgram(p.name());
        setRect(p, quad);
        glUniform2f(p.uniform("uShapeHalfSize"), 0.5f * shadow.rect.width, 0.5f * shadow.rect.height);
        glUniform1f(p.uniform("uCornerRadius"), shadow.cornerRadius);
        glUniform1f(p.uniform("uLift"), shadow.lift);
        glUniform1f(p.uniform("uOpacity"), shadow.opacity);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }

    void drawFocusRing(const FocusRing& ring) {
        constexpr float kMargin = 8.0f;
        const gl::Program& p = focusRingProgram;
        glUseProgram(p.name());
        setRect(p, {ring.rect.x - kMargin, ring.rect.y - kMargin, ring.rect.width + 2 * kMargin, ring.rect.height + 2 * kMargin});
        glUniform2f(p.uniform("uShapeHalfSize"), 0.5f * ring.rect.width, 0.5f * ring.rect.height);
        glUniform1f(p.uniform("uCornerRadius"), ring.cornerRadius);
        const glm::vec3 accent = srgbToLinear(glm::vec3(0.25f, 0.6f, 1.0f)) * 1.6f;
        glUniform3fv(p.uniform("uColor"), 1, glm::value_ptr(accent));
        glUniform1f(p.uniform("uOpacity"), ring.opacity);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }

    // Text runs drawn together, in order, behind one capture of what is beneath them all. Relief text is part of
    // its surface and needs no legibility backing.
    void drawTextRuns(const std::vector<const TextRun*>& runs) {
        std::vector<const TextRun*> flat;
        for (const TextRun* run : runs) {
            if (run->relief) drawReliefText(*run);
            else flat.push_back(run);
        }
        if (flat.empty()) return;
        if (legibilityGuard) {
            Rect covered = backingRect(text->textBounds(*flat.front()));
            for (const TextRun* run : flat) covered = unite(covered, backingRect(text->textBounds(*run)));
            captureBackdrop(covered, 1.0f);
            scene.bind();
        }
        for (const TextRun* run : flat) drawText(*run);
    }

    // Engraved or embossed text: the glyph coverage, blurred into rounded walls, becomes a height field in
    // reliefHeight (window coordinates); over the letters, the surface beneath is shaded again with its normal
    // tilted by that field's slope and the change from the surface as first drawn is added (widget.frag.glsl), so
    // the letters take light through the surface's own material.
    void drawReliefText(const TextRun& run) {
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

    static Rect backingRect(Rect bounds) {
        return {bounds.x - kBackingPadding, bounds.y - 0.5f * kBackingPadding, bounds.width + 2.0f * kBackingPadding,
                bounds.height + kBackingPadding};
    }

    // The backdrop must already hold what is beneath `run` (drawTextRuns captures it).
    void drawText(const TextRun& run) {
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

    void drawImage(const ImageQuad& image) {
        std::filesystem::path path(image.source);
        if (path.is_relative()) path = uiDirectory / path;
        Result<GLuint> texture = images.texture(path.string(), ImageEncoding::Srgb);
        if (!texture) {
            reportOnce(texture.error());
            return;
        }
        const gl::Program& p = imageProgram;
        glUseProgram(p.name());
        setRect(p, image.rect);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture.value());
        glUniform1i(p.uniform("uImage"), 0);
        glUniform1f(p.uniform("uOpacity"), image.opacity);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }

    // The model fills its widget's rectangle: a perspective camera on +z frames the mesh's bounding sphere.
    void drawModel(const ModelDraw& model) {
        std::filesystem::path path(model.source);
        if (path.is_relative()) path = uiDirectory / path;
        Result<GpuMesh> mesh = meshes.mesh(path.string());
        if (!mesh) {
            reportOnce(mesh.error());
            return;
        }
        const WindowRect w = toWindow(model.rect, 0.0f, size);
        if (w.width <= 0 || w.height <= 0) return;
        Result<const gl::Program*> program = modelPrograms.get(shadingFeatures(model.material));
        if (!program) {
            reportOnce(program.error());
            return;
        }
        const GpuMesh& m = mesh.value();
        const ModelView view = modelView(m.centre, m.radius, static_cast<float>(w.width) / static_cast<float>(w.height),
                                         model.yawDegrees, model.pitchDegrees);

        glViewport(w.x, w.y, w.width, w.height);
        clipScene(w);
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        const gl::Program& p = *program.value();
        glUseProgram(p.name());
        bindEnvironment(p);
        setMaterial(p, model.material);
        glUniformMatrix4fv(p.uniform("uObjectToWorld"), 1, GL_FALSE, glm::value_ptr(view.objectToWorld));
        glUniformMatrix3fv(p.uniform("uNormalToWorld"), 1, GL_FALSE, glm::value_ptr(view.normalToWorld));
        glUniformMatrix4fv(p.uniform("uWorldToClip"), 1, GL_FALSE, glm::value_ptr(view.worldToClip));
        glUniform3fv(p.uniform("uCameraPosition"), 1, glm::value_ptr(view.cameraPosition));
        glUniform1f(p.uniform("uOpacity"), model.opacity);
        glBindVertexArray(m.vertexArray);
        glDrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(emptyVertexArray);
        glDisable(GL_DEPTH_TEST);
        clipScene();
        glViewport(0, 0, size.width, size.height);
    }

    Result<bool> ensureTargets() {
        const bool complete = scene.ensure(size, true) && backdrop.ensure(size);
        if (!complete) return Error{"the RGBA16F render targets are incomplete on " + backend.description()};
        return true;
    }
};

Result<std::unique_ptr<Renderer>> Renderer::create(RenderBackend& backend) {
    if (!backend.makeCurrent()) return Error{"cannot make the " + backend.description() + " context current"};
    if (!gl::hasExtension("GL_EXT_color_buffer_float")) {
        return Error{"the GL driver (" + backend.description() +
                     ") cannot render to float targets (GL_EXT_color_buffer_float is missing)"};
    }
    std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    if (!fonts) {
        return Error{"cannot load the bundled font DejaVuSans-Bold.ttf: looked in $GLINT_ASSET_DIR/fonts, the installed "
                     "share/glint/fonts and the source tree's assets/fonts"};
    }
    auto impl = std::make_unique<Impl>(backend);
    struct ProgramSource {
        gl::Program* program;
        const char* vertex;
        const char* fragment;
    };
    gl::Program glyphProgram;
    const ProgramSource sources[] = {
        {&impl->shadowProgram, "quad.vert.glsl", "shadow.frag.glsl"},
        {&impl->focusRingProgram, "quad.vert.glsl", "focus_ring.frag.glsl"},
        {&impl->legibilityProgram, "legibility.vert.glsl", "legibility.frag.glsl"},
        {&impl->imageProgram, "quad.vert.glsl", "image.frag.glsl"},
        {&impl->blurProgram, "fullscreen.vert.glsl", "blur.frag.glsl"},
        {&impl->boxDownsampleProgram, "fullscreen.vert.glsl", "box_downsample.frag.glsl"},
        {&glyphProgram, "text.vert.glsl", "text.frag.glsl"},
    };
    // The variants every UI draws with are compiled now, so that a shader that does not compile is an error here.
    const std::pair<ProgramVariants*, unsigned> firstVariants[] = {
        {&impl->surfacePrograms, 0u}, {&impl->surfacePrograms, kSurfaceGlass}};
    for (auto [variants, features] : firstVariants) {
        if (Result<const gl::Program*> built = variants->get(features); !built) return Error{built.error()};
    }
    if (Result<bool> prepared = impl->post.prepare(); !prepared) return Error{prepared.error()};
    for (const ProgramSource& source : sources) {
        Result<gl::Program> built = gl::buildProgram(source.vertex, source.fragment);
        if (!built) return Error{built.error()};
        *source.program = std::move(built).value();
    }
    Result<std::unique_ptr<gl::Bloom>> bloom = gl::Bloom::create();
    if (!bloom) return Error{bloom.error()};
    impl->bloom = std::move(bloom).value();
    impl->text = std::make_unique<TextRenderer>(std::move(fonts), std::move(glyphProgram));
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() {
    // Deleting the renderer's names in any context but its own would delete that context's objects.
    const gl::AbandonObjects abandon(!impl_->useContext());
    impl_.reset();
}

Result<bool> Renderer::render(Ui& ui, const Lighting& lighting) { return impl_->frame(ui, lighting, false); }

Result<bool> Renderer::renderIfChanged(Ui& ui, const Lighting& lighting) { return impl_->frame(ui, lighting, true); }

void Renderer::Impl::drawScene(const std::vector<DrawCommand>& commands, const std::vector<Rect>& reaches,
                               const std::vector<bool>& deferred) {
    Impl& r = *this;
    const float width = static_cast<float>(r.size.width);
    // The scene: widgets over a transparent clear; the background is added in the post pass, so glass can tell
    // content behind it (alpha) from the environment behind the device (no alpha).
    r.scene.bind();
    r.clipScene();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(r.emptyVertexArray);
    std::vector<const TextRun*> lastTexts;
    for (std::size_t i = 0; i < commands.size(); ++i) {
        // A command that writes nothing inside the part drawn again is left out (its glass blur with it).
        if (r.redrawn) {
            const WindowRect touched = intersect(toWindow(reaches[i], 0.0f, r.size), *r.redrawn);
            if (touched.width <= 0 || touched.height <= 0) continue;
        }
        if (deferred[i]) {
            lastTexts.push_back(&std::get<TextRun>(commands[i]));
            continue;
        }
        r.scene.bind();
        std::visit(
            [&r](const auto& c) {
                using T = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<T, LitSurface>) {
                    // Opaque surfaces join the batch; glass flushes it and draws alone.
                    if (c.material.transmission > 0.0f) r.drawGlass(c);
                    else if (Impl::hasDetailMaps(c.material)) r.drawDetailedSurface(c);
                    else r.queueSurface(c);
                } else {
                    r.flushSurfaces();
                    if constexpr (std::is_same_v<T, LiftShadow>) r.drawShadow(c);
                    else if constexpr (std::is_same_v<T, FocusRing>) r.drawFocusRing(c);
                    else if constexpr (std::is_same_v<T, TextRun>) r.drawTextRuns({&c});
                    else if constexpr (std::is_same_v<T, ImageQuad>) r.drawImage(c);
                    else r.drawModel(c);
                }
            },
            commands[i]);
    }
    r.flushSurfaces();
    r.scene.bind();
    r.drawTextRuns(lastTexts);
    if (!r.overlayLines.empty()) {
        constexpr float kLineHeight = 18.0f;
        std::vector<TextRun> overlay;
        for (std::size_t line = 0; line < r.overlayLines.size(); ++line) {
            overlay.push_back(TextRun{{10.0f, 8.0f + kLineHeight * static_cast<float>(line), width - 20.0f, kLineHeight},
                                      r.overlayLines[line], 13.0f, glm::vec4(1.0f, 0.93f, 0.8f, 1.0f), Alignment::Start,
                                      1.0f});
        }
        std::vector<const TextRun*> runs;
        for (const TextRun& run : overlay) runs.push_back(&run);
        const bool guard = r.legibilityGuard;
        r.legibilityGuard = true;  // diagnostics must be readable over anything
        r.drawTextRuns(runs);
        r.legibilityGuard = guard;
    }
    r.drawOverlayImage();
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
}

Result<bool> Renderer::Impl::frame(Ui& ui, const Lighting& lighting, bool onlyIfChanged) {
    Impl& r = *this;
    if (Result<bool> current = r.useContext(); !current) return current;
    r.size = r.backend.framebufferSize();
    if (r.size.width <= 0 || r.size.height <= 0) return !onlyIfChanged;  // a minimised window draws nothing
    if (Result<bool> targets = r.ensureTargets(); !targets) return targets;

    // Hold one map set for the whole frame: a concurrent submit cannot mix two environment updates.
    const std::shared_ptr<const EnvironmentMaps> maps = lighting.maps();
    if (!maps) return Error{"the lighting has no environment maps yet"};
    r.environment.update(*maps);
    r.lookupRotation = lighting.orientation().lookupRotation(maps->capturedAt);

    UiTree& tree = ui.tree();
    const float width = static_cast<float>(r.size.width), height = static_cast<float>(r.size.height);
    layout(tree.root, {0.0f, 0.0f, width, height});
    FrameKey key{collectDrawList(tree), {maps->generation, r.lookupRotation, r.size, tree.background, tree.viewerDistance,
                                         tree.display, tree.lighting, tree.sourcePath, r.overlayLines, r.overlayImageRevision,
                                         r.backend.framebuffer()}};
    if (onlyIfChanged && r.lastFrame == key) return false;
    std::vector<Rect> reaches = redrawReaches(key.commands, r.textReach(tree.display.legibilityGuard));
    // The parts drawn again (none: the whole frame).
    std::optional<std::vector<WindowRect>> parts;
    if (onlyIfChanged && r.lastFrame) parts = partsToRedraw(*r.lastFrame, r.lastReaches, key, reaches, r.overlaySize.width > 0);
    r.redrawnShare = parts ? static_cast<float>(areaOf(*parts)) /
                                 (static_cast<float>(r.size.width) * static_cast<float>(r.size.height))
                           : 1.0f;
    r.lastFrame.reset();  // until this frame is drawn without error
    const std::vector<DrawCommand>& commands = key.commands;
    r.background = tree.background;
    r.viewerPosition = {0.5f * width, 0.5f * height,
                        tree.viewerDistance > 0.0f ? tree.viewerDistance : 2.5f * std::max(width, height)};
    r.legibilityGuard = tree.display.legibilityGuard;
    r.uiDirectory = std::filesystem::path(tree.sourcePath).parent_path();

    const std::vector<bool> deferred = deferrableText(commands, reaches);
    if (parts) {
        for (const WindowRect& part : *parts) {
            r.redrawn = part;
            r.drawScene(commands, reaches, deferred);
        }
        r.redrawn.reset();
    } else {
        r.drawScene(commands, reaches, deferred);
    }

    const DisplayDeclaration& display = tree.display;
    if (display.bloom > 0.0f) {
        Result<std::optional<std::vector<WindowRect>>> glow = r.bloom->draw(r.scene, parts);
        if (!glow) return Error{glow.error() + " on " + r.backend.description()};
        // The final image changes where the scene did and where the glow did.
        if (parts && glow.value()) {
            parts->insert(parts->end(), glow.value()->begin(), glow.value()->end());
            mergeNearRects(*parts, 0);
        } else {
            parts.reset();
        }
    }
    if (!r.backend.keepsFramebuffer()) parts.reset();

    const PostPass::Inputs inputs{r.scene.texture(), r.bloom->texture(), r.size, tree.background, &display, &tree.lighting};
    if (Result<bool> drawn = r.post.draw(r.backend.framebuffer(), inputs, parts); !drawn) return drawn;
    glBindVertexArray(0);

    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        char message[64];
        std::snprintf(message, sizeof message, "GL error 0x%04x while drawing the frame", error);
        return Error{message};
    }
    r.lastFrame = std::move(key);
    r.lastReaches = std::move(reaches);
    return true;
}

float Renderer::lastRedrawnShare() const { return impl_->redrawnShare; }

void Renderer::setOverlayText(std::vector<std::string> lines) { impl_->overlayLines = std::move(lines); }

void Renderer::setOverlayImage(Rgba8Image image) {
    impl_->uploadOverlay(image);
    ++impl_->overlayImageRevision;
}

Rgba8Image Renderer::readPixels() const {
    if (!impl_->useContext()) return {};
    const PixelSize size = impl_->backend.framebufferSize();
    Rgba8Image image(size.width, size.height);
    std::vector<Rgba8> bottomUp(static_cast<std::size_t>(size.width) * size.height);
    glBindFramebuffer(GL_FRAMEBUFFER, impl_->backend.framebuffer());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    // GL's first row is the bottom one; images here start at the top.
    for (int y = 0; y < size.height; ++y) {
        std::memcpy(&image.at(0, y), &bottomUp[static_cast<std::size_t>(size.height - 1 - y) * size.width],
                    sizeof(Rgba8) * static_cast<std::size_t>(size.width));
    }
    return image;
}

}  // namespace glint
