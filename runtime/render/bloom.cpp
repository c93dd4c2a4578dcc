#include "render/bloom.h"

#include <algorithm>

namespace glint::gl {
namespace {

constexpr float kThreshold = 1.0f;  // radiance above which a pixel glows

void setSourceAndTarget(const Program& p, const ColorTarget& source, const ColorTarget& target) {
    target.bind();
    bindPassSource(p, source);
    glUniform2f(p.uniform("uTargetSize"), static_cast<float>(target.size().width),
                static_cast<float>(target.size().height));
}

}  // namespace

Result<std::unique_ptr<Bloom>> Bloom::create() {
    auto bloom = std::unique_ptr<Bloom>(new Bloom());
    const std::pair<Program*, const char*> programs[] = {{&bloom->prefilter_, "bloom_prefilter.frag.glsl"},
                                                          {&bloom->down_, "bloom_downsample.frag.glsl"},
                                                          {&bloom->up_, "bloom_upsample.frag.glsl"}};
    for (const auto& [program, fragment] : programs) {
        Result<Program> built = buildProgram("fullscreen.vert.glsl", fragment);
        if (!built) return Error{built.error()};
        *program = std::move(built).value();
    }
    return bloom;
}

Result<bool> Bloom::draw(const ColorTarget& scene) {
    const PixelSize frame = scene.size();
    PixelSize level{(frame.width + 3) / 4, (frame.height + 3) / 4};  // quarter resolution
    for (ColorTarget& target : levels_) {
        if (!target.ensure(level)) return Error{"the RGBA16F bloom targets are incomplete"};
        level = {std::max(level.width / 2, 1), std::max(level.height / 2, 1)};
    }
    glDisable(GL_BLEND);
    // Down: threshold straight into quarter resolution, then halve three more times.
    glUseProgram(prefilter_.name());
    setSourceAndTarget(prefilter_, scene, levels_[0]);
    glUniform1f(prefilter_.uniform("uThreshold"), kThreshold);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glUseProgram(down_.name());
    for (int i = 1; i < kLevels; ++i) {
        setSourceAndTarget(down_, levels_[i - 1], levels_[i]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    // Up: add each smaller level onto the next larger one.
    glUseProgram(up_.name());
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (int i = kLevels - 2; i >= 0; --i) {
        setSourceAndTarget(up_, levels_[i + 1], levels_[i]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisable(GL_BLEND);
    return true;
}

}  // namespace glint::gl
