// The frame: an HDR scene pass over the draw list (lit surfaces, glass, text, images), bloom, then the post
// pass into the backend's framebuffer. See docs/architecture.md.
#include "renderer_impl.h"

#include "markup/ui_internals.h"
#include "rect_merge.h"
#include "text/asset_directory.h"
#include "text/font_weight.h"

#include <algorithm>
#include <cstring>

namespace glint {

using WindowRect = gl::WindowRect;

Result<std::unique_ptr<Renderer>> Renderer::create(RenderBackend& backend) {
    if (!backend.makeCurrent()) return Error{backend.makeCurrentError()};
    if (!gl::hasExtension("GL_EXT_color_buffer_float")) {
        return Error{"the GL driver (" + backend.description() +
                     ") cannot render to float targets (GL_EXT_color_buffer_float is missing)"};
    }
    std::shared_ptr<FontLibrary> fonts = FontLibrary::shared();
    if (!fonts) {
        const AssetDirectory& assets = assetDirectory();
        if (!assets.path.empty()) {
            return Error{"cannot load the bundled fonts (" + std::string(kFontFiles[0]) + ", " +
                         std::string(kFontFiles[1]) + ") in '" + assets.path + "'"};
        }
        std::string searched;
        for (const std::string& directory : assets.searched) {
            searched += (searched.empty() ? "'" : ", '") + directory + "'";
        }
        return Error{std::string("cannot load the bundled font: no asset folder holds ") + kDefaultFontFile +
                     " (looked in " + searched + "); set GLINT_ASSET_DIR to the installed share/glint"};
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
        {&impl->flatFillProgram, "quad.vert.glsl", "flat_fill.frag.glsl"},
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
    r.commandClip.reset();
    r.clipScene();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(r.emptyVertexArray);
    std::vector<const TextRun*> lastTexts;
    // A command that writes nothing inside its clip, or inside the part drawn again, is left out (its glass blur
    // with it); text that nothing drawn after it touches waits for the end.
    std::vector<bool> inPlace(commands.size());
    for (std::size_t i = 0; i < commands.size(); ++i) {
        WindowRect touched = toWindow(writtenPart(commands[i], reaches[i]), 0.0f, r.size);
        if (r.redrawn) touched = intersect(touched, *r.redrawn);
        if (touched.width <= 0 || touched.height <= 0) continue;
        if (deferred[i]) lastTexts.push_back(&std::get<TextRun>(commands[i]));
        else inPlace[i] = true;
    }
    const GlassCaptures glass = planGlassCaptures(commands, reaches, inPlace, r.uiScale, r.size,
                                                  r.nextFrame.frame.settings.glassStep >= GlassStep::LowerBlurResolution);
    std::size_t nextCapture = 0;
    for (std::size_t i = 0; i < commands.size(); ++i) {
        if (!inPlace[i]) continue;
        if (nextCapture < glass.captures.size() && glass.captures[nextCapture].before == i) {
            r.captureGlassBackdrop(glass.captures[nextCapture++]);
        }
        r.scene.bind();
        r.useCommandClip(clipOf(commands[i]));
        std::visit(
            [&r, blur = glass.blurOf[i]](const auto& c) {
                using T = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<T, LitSurface>) {
                    // Opaque surfaces join the batch; glass flushes it and draws alone.
                    if (c.material.transmission > 0.0f) r.drawGlass(c, blur);
                    else if (Impl::hasDetailMaps(c.material)) r.drawDetailedSurface(c);
                    else r.queueSurface(c);
                } else {
                    r.flushSurfaces();
                    if constexpr (std::is_same_v<T, LiftShadow>) r.drawShadow(c);
                    else if constexpr (std::is_same_v<T, FocusRing>) r.drawFocusRing(c);
                    else if constexpr (std::is_same_v<T, FlatFill>) r.drawFlatFill(c);
                    else if constexpr (std::is_same_v<T, TextRun>) r.drawTextRuns({&c});
                    else if constexpr (std::is_same_v<T, ImageQuad>) r.drawImage(c);
                    else if constexpr (std::is_same_v<T, GlassGroupDraw>) r.drawGlassGroup(c, blur);
                    else r.drawModel(c);
                }
            },
            commands[i]);
    }
    r.flushSurfaces();
    r.scene.bind();
    r.drawTextRuns(lastTexts);
    r.useCommandClip(std::nullopt);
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

    FrameKey& key = r.nextFrame;
    UiInternals::prepareFrame(ui, r.size, r.backend.devicePixelRatio(), key.frame);
    key.frame.settings.mapGeneration = maps->generation;
    key.frame.settings.lookupRotation = lighting.orientation().lookupRotation(maps->capturedAt);
    key.renderer.overlayLines = r.overlayLines;
    key.renderer.overlayImageRevision = r.overlayImageRevision;
    key.renderer.framebuffer = r.backend.framebuffer();
    if (onlyIfChanged && r.lastFrameDrawn && r.lastFrame == key) return false;
    return r.drawNextFrame(*maps, onlyIfChanged);
}

Result<bool> Renderer::Impl::drawNextFrame(const EnvironmentMaps& maps, bool inParts) {
    Impl& r = *this;
    const FrameKey& key = r.nextFrame;
    const FrameSettings& settings = key.frame.settings;
    const std::vector<DrawCommand>& commands = key.frame.commands;
    r.environment.update(maps);
    r.lookupRotation = settings.lookupRotation;
    r.uiScale = settings.scale;
    std::vector<Rect> reaches =
        redrawReaches(commands, r.textReach(settings.display.legibilityGuard), settings.scale);
    // The parts drawn again (none: the whole frame).
    std::optional<std::vector<WindowRect>> parts;
    if (inParts && r.lastFrameDrawn) {
        parts = partsToRedraw(r.lastFrame, r.lastReaches, key, reaches, r.overlaySize.width > 0);
    }
    r.redrawnShare = parts ? static_cast<float>(areaOf(*parts)) /
                                 (static_cast<float>(r.size.width) * static_cast<float>(r.size.height))
                           : 1.0f;
    r.lastFrameDrawn = false;  // until this frame is drawn without error
    const float width = static_cast<float>(r.size.width), height = static_cast<float>(r.size.height);
    r.background = settings.background;
    r.viewerPosition = {0.5f * width, 0.5f * height,
                        settings.viewerDistance > 0.0f ? settings.viewerDistance : 2.5f * std::max(width, height)};
    r.legibilityGuard = settings.display.legibilityGuard;
    r.uiDirectory = std::filesystem::path(settings.sourcePath).parent_path();

    const std::vector<bool> deferred = deferrableText(commands, reaches);
    r.backdropCaptures = 0;
    if (parts) {
        for (const WindowRect& part : *parts) {
            r.redrawn = part;
            r.drawScene(commands, reaches, deferred);
        }
        r.redrawn.reset();
    } else {
        r.drawScene(commands, reaches, deferred);
    }

    const DisplayDeclaration& display = settings.display;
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

    const PostPass::Inputs inputs{r.scene.texture(), r.bloom->texture(), r.size, settings.background, &display,
                                  &settings.lighting};
    if (Result<bool> drawn = r.post.draw(r.backend.framebuffer(), inputs, parts); !drawn) return drawn;
    glBindVertexArray(0);

    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        char message[64];
        std::snprintf(message, sizeof message, "GL error 0x%04x while drawing the frame", error);
        return Error{message};
    }
    std::swap(r.nextFrame, r.lastFrame);
    r.lastFrameDrawn = true;
    r.lastBackdropCaptures = r.backdropCaptures;
    r.lastReaches = std::move(reaches);
    return true;
}

float Renderer::lastRedrawnShare() const { return impl_->redrawnShare; }

int Renderer::lastBackdropCaptures() const { return impl_->lastBackdropCaptures; }

void Renderer::setOverlayText(std::vector<std::string> lines) { impl_->overlayLines = std::move(lines); }

void Renderer::setOverlayImage(Rgba8Image image) {
    impl_->uploadOverlay(image);
    ++impl_->overlayImageRevision;
}

void Renderer::reloadFiles() {
    if (!impl_->useContext()) return;
    impl_->images.clear();
    impl_->meshes.clear();
    impl_->reportedProblems.clear();
    impl_->lastFrameDrawn = false;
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
