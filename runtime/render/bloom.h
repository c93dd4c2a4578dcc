#pragma once
// Bloom, the seed's future work: radiance above 1.0 glows. The bright part of the frame goes straight to quarter
// resolution (bloom_prefilter.frag.glsl), is halved three more times with a 13-tap filter
// (bloom_downsample.frag.glsl) and comes back up through a tent read as four bilinear taps
// (bloom_upsample.frag.glsl), each level added onto the next larger one. The post pass adds the quarter-resolution result, scaled by the UI's bloom strength.
#include <glint/Result.h>

#include "render/gl_program.h"
#include "render/gl_target.h"

#include <array>
#include <memory>

namespace glint::gl {

class Bloom {
public:
    // Compiles the chain's programs; an error names the shader that does not compile.
    static Result<std::unique_ptr<Bloom>> create();

    // Draws the chain from `scene` (its levels follow the scene's size); leaves blending off. An error says when
    // the driver could not complete a level.
    Result<bool> draw(const ColorTarget& scene);

    // The glow at quarter resolution, once drawn.
    GLuint texture() const { return levels_[0].texture(); }

private:
    static constexpr int kLevels = 4;
    Program prefilter_, down_, up_;
    std::array<ColorTarget, kLevels> levels_;
};

}  // namespace glint::gl
