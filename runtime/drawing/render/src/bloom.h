#pragma once
// Bloom, the seed's future work: radiance above 1.0 glows. The bright part of the frame goes straight to quarter
// resolution (bloom_prefilter.frag.glsl), is halved three more times with a 13-tap filter
// (bloom_downsample.frag.glsl) and comes back up through a tent read as four bilinear taps
// (bloom_upsample.frag.glsl): each level plus everything below it, brought up. The post pass adds the
// quarter-resolution result, scaled by the UI's bloom strength.
#include <glint/Result.h>

#include "gl_program.h"
#include "gl_target.h"

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace glint::gl {

class Bloom {
public:
    // Compiles the chain's programs; an error names the shader that does not compile.
    static Result<std::unique_ptr<Bloom>> create();

    // Draws the chain from `scene` (its levels follow the scene's size); leaves blending and the scissor off.
    // With `changed`, the parts of the scene that differ from the scene of the last draw, only the texels the
    // changes can reach are drawn again (the levels keep what they held), and the result is the parts of the
    // frame (window pixels) whose glow may differ; none when everything was drawn. An error says when the
    // driver could not complete a level.
    Result<std::optional<std::vector<WindowRect>>> draw(const ColorTarget& scene,
                                                        const std::optional<std::vector<WindowRect>>& changed);

    // The glow at quarter resolution, once drawn.
    GLuint texture() const { return sums_[0].texture(); }

private:
    static constexpr int kLevels = 4;
    Program prefilter_, down_, up_;
    // Each level alone (the bright part at quarter resolution, then halved), and each level with the ones below
    // it brought up (the smallest level is its own sum). Kept apart so that a level can be filtered down again
    // where it changed while the sums beside it stay.
    std::array<ColorTarget, kLevels> levels_;
    std::array<ColorTarget, kLevels - 1> sums_;
};

}  // namespace glint::gl
