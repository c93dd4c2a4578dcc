#include <glint/Renderer.h>

#include "render/environment_textures.h"
#include "render/gl.h"
#include "render/gl_program.h"
#include "widgets/layout.h"
#include "widgets/surfaces.h"
#include "widgets/ui_tree.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace glint {
namespace {

bool hasGlExtension(const char* name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* extension = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (extension != nullptr && std::strcmp(extension, name) == 0) return true;
    }
    return false;
}

struct WidgetUniforms {
    GLint rect, viewportSize, viewerPosition, halfSize, cornerRadius, bevelProfile, bevelWidth, curvature;
    GLint albedo, specularColor, roughness, attDiffuse, attReflection, opacity;
    GLint specularMap, diffuseMap, specularMaxLevel, lookupRotation;

    explicit WidgetUniforms(const gl::Program& p)
        : rect(p.uniform("uRect")), viewportSize(p.uniform("uViewportSize")),
          viewerPosition(p.uniform("uViewerPosition")), halfSize(p.uniform("uHalfSize")),
          cornerRadius(p.uniform("uCornerRadius")), bevelProfile(p.uniform("uBevelProfile")),
          bevelWidth(p.uniform("uBevelWidth")), curvature(p.uniform("uCurvature")), albedo(p.uniform("uAlbedo")),
          specularColor(p.uniform("uSpecularColor")), roughness(p.uniform("uRoughness")),
          attDiffuse(p.uniform("uAttDiffuse")), attReflection(p.uniform("uAttReflection")),
          opacity(p.uniform("uOpacity")), specularMap(p.uniform("uSpecularMap")),
          diffuseMap(p.uniform("uDiffuseMap")), specularMaxLevel(p.uniform("uSpecularMaxLevel")),
          lookupRotation(p.uniform("uLookupRotation")) {}
};

int toneMapIndex(ToneMapOperator op) {
    switch (op) {
        case ToneMapOperator::Highlight: return 0;
        case ToneMapOperator::Aces: return 1;
        case ToneMapOperator::Reinhard: return 2;
        case ToneMapOperator::Clamp: return 3;
    }
    return 0;
}

int bevelIndex(BevelProfile profile) {
    switch (profile) {
        case BevelProfile::Flat: return 0;
        case BevelProfile::Round: return 1;
        case BevelProfile::Chamfer: return 2;
    }
    return 0;
}

}  // namespace

struct Renderer::Impl {
    RenderBackend& backend;
    gl::Program widgetProgram;
    gl::Program toneMapProgram;
    WidgetUniforms widget;
    GLint toneMapFrame, toneMapExposure, toneMapOperator;
    GLuint vertexArray = 0;
    GLuint hdrTexture = 0;
    GLuint hdrFramebuffer = 0;
    PixelSize hdrSize;
    EnvironmentTextures environment;

    Impl(RenderBackend& b, gl::Program widgetP, gl::Program toneMapP)
        : backend(b), widgetProgram(std::move(widgetP)), toneMapProgram(std::move(toneMapP)),
          widget(widgetProgram), toneMapFrame(toneMapProgram.uniform("uHdrFrame")),
          toneMapExposure(toneMapProgram.uniform("uExposureScale")),
          toneMapOperator(toneMapProgram.uniform("uOperator")) {
        glGenVertexArrays(1, &vertexArray);
    }

    ~Impl() {
        glDeleteVertexArrays(1, &vertexArray);
        glDeleteFramebuffers(1, &hdrFramebuffer);
        glDeleteTextures(1, &hdrTexture);
    }

    Result<bool> ensureHdrTarget(PixelSize size) {
        if (hdrFramebuffer != 0 && size.width == hdrSize.width && size.height == hdrSize.height) return true;
        if (hdrTexture == 0) glGenTextures(1, &hdrTexture);
        if (hdrFramebuffer == 0) glGenFramebuffers(1, &hdrFramebuffer);
        glBindTexture(GL_TEXTURE_2D, hdrTexture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, size.width, size.height, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, hdrFramebuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, hdrTexture, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            return Error{"the RGBA16F HDR framebuffer is incomplete"};
        }
        hdrSize = size;
        return true;
    }

    void drawSurfaces(const std::vector<Surface>& surfaces, PixelSize size, float viewerDistance,
                      const glm::mat3& lookupRotation) {
        glUseProgram(widgetProgram.name());
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, environment.specular());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, environment.diffuse());
        glUniform1i(widget.specularMap, 0);
        glUniform1i(widget.diffuseMap, 1);
        glUniform1f(widget.specularMaxLevel, environment.specularMaxLevel());
        glUniformMatrix3fv(widget.lookupRotation, 1, GL_FALSE, glm::value_ptr(lookupRotation));
        const float width = static_cast<float>(size.width), height = static_cast<float>(size.height);
        glUniform2f(widget.viewportSize, width, height);
        glUniform3f(widget.viewerPosition, 0.5f * width, 0.5f * height,
                    viewerDistance > 0.0f ? viewerDistance : 2.5f * std::max(width, height));
        for (const Surface& surface : surfaces) {
            const Material& m = surface.material;
            glUniform4f(widget.rect, surface.rect.x, surface.rect.y, surface.rect.width, surface.rect.height);
            glUniform2f(widget.halfSize, 0.5f * surface.rect.width, 0.5f * surface.rect.height);
            glUniform1f(widget.cornerRadius, surface.shape.cornerRadius);
            glUniform1i(widget.bevelProfile, bevelIndex(surface.shape.bevel));
            glUniform1f(widget.bevelWidth, surface.shape.bevelWidth);
            glUniform1f(widget.curvature, surface.shape.curvature);
            glUniform3fv(widget.albedo, 1, glm::value_ptr(m.albedo));
            glUniform3fv(widget.specularColor, 1, glm::value_ptr(m.specularColor));
            glUniform1f(widget.roughness, m.roughness);
            glUniform1f(widget.attDiffuse, m.attDiffuse);
            glUniform1f(widget.attReflection, m.attReflection);
            glUniform1f(widget.opacity, surface.opacity);
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        }
    }
};

Result<std::unique_ptr<Renderer>> Renderer::create(RenderBackend& backend) {
    if (!backend.makeCurrent()) return Error{"cannot make the " + backend.description() + " context current"};
    if (!hasGlExtension("GL_EXT_color_buffer_float")) {
        return Error{"the GL driver (" + backend.description() +
                     ") cannot render to float targets (GL_EXT_color_buffer_float is missing)"};
    }
    Result<gl::Program> widgetProgram = gl::buildProgram("widget.vert.glsl", "widget.frag.glsl");
    if (!widgetProgram) return Error{widgetProgram.error()};
    Result<gl::Program> toneMapProgram = gl::buildProgram("fullscreen.vert.glsl", "tonemap.frag.glsl");
    if (!toneMapProgram) return Error{toneMapProgram.error()};
    auto impl = std::make_unique<Impl>(backend, std::move(widgetProgram).value(), std::move(toneMapProgram).value());
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<bool> Renderer::render(Ui& ui, const Lighting& lighting) {
    Impl& r = *impl_;
    if (!r.backend.makeCurrent()) return Error{"cannot make the " + r.backend.description() + " context current"};
    const PixelSize size = r.backend.framebufferSize();
    if (size.width <= 0 || size.height <= 0) return true;  // a minimised window draws nothing
    if (Result<bool> target = r.ensureHdrTarget(size); !target) return target;

    // Hold one map set for the whole frame: a concurrent submit cannot mix two environment updates.
    const std::shared_ptr<const EnvironmentMaps> maps = lighting.maps();
    if (!maps) return Error{"the lighting has no environment maps yet"};
    r.environment.update(*maps);

    UiTree& tree = ui.tree();
    layout(tree.root, {0.0f, 0.0f, static_cast<float>(size.width), static_cast<float>(size.height)});
    const std::vector<Surface> surfaces = collectSurfaces(tree.root);

    glBindFramebuffer(GL_FRAMEBUFFER, r.hdrFramebuffer);
    glViewport(0, 0, size.width, size.height);
    glClearColor(tree.background.r, tree.background.g, tree.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(r.vertexArray);
    r.drawSurfaces(surfaces, size, tree.viewerDistance, lighting.orientation().lookupRotation(maps->capturedAt));
    glDisable(GL_BLEND);

    glBindFramebuffer(GL_FRAMEBUFFER, r.backend.framebuffer());
    glViewport(0, 0, size.width, size.height);
    glUseProgram(r.toneMapProgram.name());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r.hdrTexture);
    glUniform1i(r.toneMapFrame, 0);
    glUniform1f(r.toneMapExposure, std::exp2(tree.lighting.exposureEv));
    glUniform1i(r.toneMapOperator, toneMapIndex(tree.lighting.toneMap));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);

    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        return Error{"GL error 0x" + std::to_string(error) + " while drawing the frame"};
    }
    return true;
}

Rgba8Image Renderer::readPixels() const {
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
