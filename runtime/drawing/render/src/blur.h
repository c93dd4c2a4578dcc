#pragma once
// Separable Gaussian blur passes (blur.frag.glsl), and the blur behind glass built on them.
#include <glint/Result.h>

#include "gl_program.h"
#include "gl_target.h"

#include <glm/vec2.hpp>

#include <array>
#include <vector>

namespace glint::gl {

// One side of a separable Gaussian as blur.frag.glsl reads it: the centre texel's weight, and pairs of
// neighbouring texels (i, i + 1) read by one bilinear tap at `offsets[k]` (between them, where their weights
// balance) with their summed weight `weights[k]`, on each side. The weights sum to 1 over both sides.
struct GaussianTaps {
    static constexpr int kMaxPairs = 24;  // a radius of 48 texels, 3 sigma at sigma 16
    float centreWeight = 1.0f;
    int pairs = 0;
    std::array<float, kMaxPairs> offsets{}, weights{};
};
GaussianTaps gaussianTaps(float sigmaTexels);

// One direction of blur.frag.glsl from `source` into `target` of the same size, inside the scissor set, with a
// Gaussian of `sigmaTexels`. `blur` must be the program in use, and blending off: the pass replaces the target.
void blurPass(const Program& blur, const ColorTarget& source, const ColorTarget& target, glm::vec2 direction,
              float sigmaTexels);

// What glass reads: window pixel p (y up) is at texture coordinate p * uvPerPixel of `texture`.
struct BlurredBackdrop {
    GLuint texture = 0;
    glm::vec2 uvPerPixel{0.0f};
};

// The content behind a glass panel blurred with a Gaussian of sigma window pixels. A wide Gaussian has no detail
// that needs every pixel, so the backdrop is first reduced by 2 or 4 with a box filter (box_downsample.frag.glsl)
// and blurred at that resolution, where the kernel is 2 or 4 times narrower and covers 4 or 16 times fewer
// pixels. The box, and the bilinear reads that bring the result back to full resolution, widen the Gaussian a
// little; the sigma blurred at the reduced resolution is narrowed to make up for it.
class BackdropBlur {
public:
    // By how much the backdrop is reduced for `sigmaPixels`: 1 (the backdrop itself, unblurred) below half a
    // pixel, 4 from 8 pixels on (the narrowed sigma is then at least about 1.9 reduced texels), else 2. `coarser`
    // (the frame budget's LowerBlurResolution) doubles a reduction of 2 or 4: a quarter of the texels, and a
    // blur that is wider than asked where the box and the bilinear reads alone exceed the sigma.
    static int reductionFor(float sigmaPixels, bool coarser = false);
    static constexpr int kMaxReduction = 8;

    // The sigma, in reduced texels, that the separable passes blur with so that the whole chain (box of
    // `reduction` pixels, Gaussian, bilinear upsampling) has a variance of sigmaPixels^2.
    static float reducedSigma(float sigmaPixels, int reduction);

    // Blurs `source`, reduced by `reduction` (reductionFor), inside `regions` (window pixels, y up, none
    // overlapping another); each must reach 3 sigma
    // beyond what is read back in it. Each pass runs over every region before the next pass starts, so that
    // neighbouring regions read each other's input, never a result. The passes draw into targets of their own,
    // so `source` may be the scene being drawn; with a reduction of 1 the result is `source` itself, which must
    // then be a copy. Targets are allocated on first use; an error says when the driver could not complete them.
    Result<BlurredBackdrop> blur(const ColorTarget& source, const std::vector<WindowRect>& regions,
                                 float sigmaPixels, int reduction, const Program& downsample, const Program& blur);

private:
    std::array<ColorTarget, 3> reduced_, scratch_;  // for reductions 2, 4 and 8
};

}  // namespace glint::gl
