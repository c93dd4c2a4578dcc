// The scene's draws other than text: lit surfaces in instanced batches (with their detail maps), glass over the
// blurred backdrop, lift shadows, focus rings, pictures and models.
#include "renderer_impl.h"

#include <glint/Color.h>

#include "glass_veil.h"
#include "model_view.h"
#include "widgets/ui_files.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <utility>

namespace glint {

void Renderer::Impl::bindEnvironment(const gl::Program& program) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, environment.specular());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, environment.diffuse());
    glUniform1i(program.uniform("uSpecularMap"), 0);
    glUniform1i(program.uniform("uDiffuseMap"), 1);
    glUniform1f(program.uniform("uSpecularMaxLevel"), environment.specularMaxLevel());
    glUniformMatrix3fv(program.uniform("uLookupRotation"), 1, GL_FALSE, glm::value_ptr(lookupRotation));
}

void Renderer::Impl::setMaterial(const gl::Program& p, const Material& m) {
    glUniform3fv(p.uniform("uMaterial.albedo"), 1, glm::value_ptr(m.albedo));
    glUniform3fv(p.uniform("uMaterial.specularColor"), 1, glm::value_ptr(m.specularColor));
    glUniform1f(p.uniform("uMaterial.roughness"), m.roughness);
    glUniform1f(p.uniform("uMaterial.attDiffuse"), m.attDiffuse);
    glUniform1f(p.uniform("uMaterial.attReflection"), m.attReflection);
    glUniform1f(p.uniform("uMaterial.anisotropy"), m.anisotropy);
    glUniform2f(p.uniform("uMaterial.brushDirection"), std::cos(glm::radians(m.brushAngleDegrees)),
                std::sin(glm::radians(m.brushAngleDegrees)));
}

void Renderer::Impl::setRect(const gl::Program& program, Rect rect) {
    glUniform4f(program.uniform("uRect"), rect.x, rect.y, rect.width, rect.height);
    glUniform2f(program.uniform("uViewportSize"), viewport().x, viewport().y);
    glUniform2f(program.uniform("uHalfSize"), 0.5f * rect.width, 0.5f * rect.height);
}

void Renderer::Impl::copyToBackdrop(const std::vector<WindowRect>& regions) {
    // What a clipped command reads does not stop at its clip: the copy is scissored by the part drawn again only.
    const std::optional<WindowRect> clip = std::exchange(commandClip, std::nullopt);
    clipScene();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene.framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, backdrop.framebuffer());
    for (const WindowRect& w : regions) {
        glBlitFramebuffer(w.x, w.y, w.x + w.width, w.y + w.height, w.x, w.y, w.x + w.width, w.y + w.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    commandClip = clip;
    clipScene();
}

void Renderer::Impl::queueSurface(const LitSurface& s) {
    const unsigned features = shadingFeatures(s.material);
    if (features != batchFeatures) flushSurfaces();
    batchFeatures = features;
    surfaces.append(s);
}

void Renderer::Impl::flushSurfaces() {
    if (surfaces.empty()) return;
    if (useSurfaceProgram(batchFeatures)) drawQueuedInstances();
    surfaces.clear();
}

void Renderer::Impl::drawQueuedInstances() {
    surfaces.draw();
    glBindVertexArray(emptyVertexArray);
}

bool Renderer::Impl::useSurfaceProgram(unsigned features) {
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

Renderer::Impl::DetailMaps Renderer::Impl::loadDetailMaps(const Material& m) {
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

void Renderer::Impl::bindDetailMaps(const DetailMaps& maps, const Material& m) {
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

void Renderer::Impl::drawDetailedSurface(const LitSurface& s) {
    flushSurfaces();
    const DetailMaps maps = loadDetailMaps(s.material);
    if (!useSurfaceProgram(shadingFeatures(s.material) | maps.features)) return;
    bindDetailMaps(maps, s.material);
    surfaces.append(s);
    drawQueuedInstances();
}

void Renderer::Impl::captureGlassBackdrop(const GlassCaptures::Capture& capture) {
    flushSurfaces();
    ++backdropCaptures;
    while (glassBlurs.size() < capture.blurs.size()) glassBlurs.push_back(std::make_unique<gl::BackdropBlur>());
    capturedBlurs.clear();
    for (std::size_t k = 0; k < capture.blurs.size(); ++k) {
        const GlassCaptures::Blur& b = capture.blurs[k];
        // A blur reads the scene itself, drawing into targets of its own; clear glass reads a copy of what is
        // behind it, since a draw cannot read the target it draws into.
        const bool clear = b.reduction == 1;
        if (clear) copyToBackdrop(b.regions);
        capturedBlurs.push_back(glassBlurs[k]->blur(clear ? backdrop : scene, b.regions, b.sigmaPixels, b.reduction,
                                                    boxDownsampleProgram, blurProgram));
    }
    scene.bind();
    clipScene();
}

void Renderer::Impl::drawGlass(const LitSurface& s, int blur, unsigned shapeFeatures) {
    flushSurfaces();
    const Material& m = s.material;
    const Result<gl::BlurredBackdrop>& behind = capturedBlurs[static_cast<std::size_t>(blur)];
    if (!behind) {
        reportOnce(behind.error() + " on " + backend.description());
        return;
    }
    // A glass variant's veil is the legibility guard's: <ui legibility-guard="false"> leaves the glass unveiled.
    const GlassAdaptation& variant = s.glass;
    const bool veilsForText = variant.veilsForText && variant.legibleText && legibilityGuard;
    const bool veiled = variant.tintAmount > 0.0f || veilsForText;
    if (!useSurfaceProgram(shadingFeatures(m) | shapeFeatures | (veiled ? unsigned{kSurfaceVeil} : 0u))) return;
    const gl::Program& p = *surfaceProgram;
    if (veiled) {
        const glm::vec3 legible = variant.legibleText.value_or(glm::vec3(0.0f));
        glUniform4f(p.uniform("uTintLayer"), variant.tintColor.r, variant.tintColor.g, variant.tintColor.b,
                    variant.tintAmount);
        glUniform4f(p.uniform("uLegibleText"), legible.r, legible.g, legible.b, veilsForText ? kGlassContrast : 0.0f);
    }
    glUniform1f(p.uniform("uTransmission"), m.transmission);
    glUniform1f(p.uniform("uIndexOfRefraction"), m.indexOfRefraction);
    glUniform1f(p.uniform("uFrost"), m.frost);
    glUniform3fv(p.uniform("uTransmissionTint"), 1, glm::value_ptr(m.transmissionTint));
    glUniform1f(p.uniform("uGlassThickness"), kGlassThicknessPixels * uiScale);
    glUniform1f(p.uniform("uLensThickness"), m.thickness * uiScale);
    glUniform1f(p.uniform("uDispersion"), m.dispersion);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, behind.value().texture);
    glUniform1i(p.uniform("uBackdrop"), 2);
    glUniform2fv(p.uniform("uBackdropUvPerPixel"), 1, glm::value_ptr(behind.value().uvPerPixel));
    if (shapeFeatures & kSurfaceGlassGroup) bindGroupMembers();
    surfaces.append(s);
    drawQueuedInstances();
}

void Renderer::Impl::drawShadow(const LiftShadow& shadow) {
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

void Renderer::Impl::drawFocusRing(const FocusRing& ring) {
    const float margin = kFocusRingMargin * uiScale;
    const gl::Program& p = focusRingProgram;
    glUseProgram(p.name());
    setRect(p, {ring.rect.x - margin, ring.rect.y - margin, ring.rect.width + 2 * margin, ring.rect.height + 2 * margin});
    glUniform1f(p.uniform("uScale"), uiScale);
    glUniform2f(p.uniform("uShapeHalfSize"), 0.5f * ring.rect.width, 0.5f * ring.rect.height);
    glUniform1f(p.uniform("uCornerRadius"), ring.cornerRadius);
    const glm::vec3 accent = srgbToLinear(glm::vec3(0.25f, 0.6f, 1.0f)) * 1.6f;
    glUniform3fv(p.uniform("uColor"), 1, glm::value_ptr(accent));
    glUniform1f(p.uniform("uOpacity"), ring.opacity);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void Renderer::Impl::drawFlatFill(const FlatFill& fill) {
    const gl::Program& p = flatFillProgram;
    glUseProgram(p.name());
    setRect(p, fill.rect);
    glUniform2f(p.uniform("uShapeHalfSize"), 0.5f * fill.rect.width, 0.5f * fill.rect.height);
    glUniform1f(p.uniform("uCornerRadius"), fill.cornerRadius);
    // In linear light as text colours are, so that a background and a label of one colour match.
    const glm::vec3 linear = srgbToLinear(glm::vec3(fill.color));
    glUniform4f(p.uniform("uColor"), linear.r, linear.g, linear.b, fill.color.a * fill.opacity);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void Renderer::Impl::drawImage(const ImageQuad& image) {
    Result<GLuint> texture = images.texture(widgetFilePath(uiDirectory, image.source).string(), ImageEncoding::Srgb);
    if (!texture) {
        reportOnce(image.sourcePlace.empty() ? texture.error() : image.sourcePlace + ": " + texture.error());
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

void Renderer::Impl::drawModel(const ModelDraw& model) {
    Result<GpuMesh> mesh = meshes.mesh(widgetFilePath(uiDirectory, model.source).string());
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

}  // namespace glint
