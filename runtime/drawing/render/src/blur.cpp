#include "blur.h"

#include <algorithm>
#include <cmath>

namespace glint::gl {

GaussianTaps gaussianTaps(float sigmaTexels) {
    GaussianTaps taps;
    if (sigmaTexels < 0.5f) return taps;
    const int radius = static_cast<int>(std::min(std::ceil(3.0f * sigmaTexels), 2.0f * GaussianTaps::kMaxPairs));
    const auto gaussian = [sigmaTexels](int i) {
        return std::exp(-static_cast<float>(i * i) / (2.0f * sigmaTexels * sigmaTexels));
    };
    float total = 1.0f;
    for (int i = 1; i <= radius; i += 2) {
        const float w0 = gaussian(i), w1 = gaussian(i + 1);
        taps.offsets[static_cast<std::size_t>(taps.pairs)] = (static_cast<float>(i) * w0 + static_cast<float>(i + 1) * w1) / (w0 + w1);
        taps.weights[static_cast<std::size_t>(taps.pairs)] = w0 + w1;
        total += 2.0f * (w0 + w1);
        ++taps.pairs;
    }
    taps.centreWeight = 1.0f / total;
    for (int k = 0; k < taps.pairs; ++k) taps.weights[static_cast<std::size_t>(k)] /= total;
    return taps;
}

void blurPass(const Program& blur, const ColorTarget& source, const ColorTarget& target, glm::vec2 direction,
              float sigmaTexels) {
    target.bind();
    bindPassSource(blur, source);
    // The weights are the same for every pixel: computed here once, not per pixel and tap in the shader, where
    // exp() is a polynomial of its own on a software rasteriser (it cost half of the blur behind glass).
    const GaussianTaps taps = gaussianTaps(sigmaTexels);
    glUniform1f(blur.uniform("uCentreWeight"), taps.centreWeight);
    glUniform1i(blur.uniform("uPairs"), taps.pairs);
    glUniform1fv(blur.uniform("uOffsets"), GaussianTaps::kMaxPairs, taps.offsets.data());
    glUniform1fv(blur.uniform("uWeights"), GaussianTaps::kMaxPairs, taps.weights.data());
    glUniform2f(blur.uniform("uDirection"), direction.x, direction.y);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

int BackdropBlur::reductionFor(float sigmaPixels, bool coarser) {
    if (sigmaPixels < 0.5f) return 1;
    return (sigmaPixels >= 8.0f ? 4 : 2) * (coarser ? 2 : 1);
}

float BackdropBlur::reducedSigma(float sigmaPixels, int reduction) {
    const float f = static_cast<float>(reduction);
    // A box of f pixels has the variance (f^2 - 1) / 12; bilinear reads of texels f pixels apart are a tent
    // of half-width f, variance f^2 / 6. Variances of filters applied in turn add.
    const float added = (f * f - 1.0f) / 12.0f + f * f / 6.0f;
    return std::sqrt(std::max(sigmaPixels * sigmaPixels - added, 0.0f)) / f;
}

Result<BlurredBackdrop> BackdropBlur::blur(const ColorTarget& source, const std::vector<WindowRect>& regions,
                                           float sigmaPixels, int reduction, const Program& downsample,
                                           const Program& blur) {
    const PixelSize full = source.size();
    if (reduction == 1) {
        return BlurredBackdrop{source.texture(), {1.0f / static_cast<float>(full.width),
                                                    1.0f / static_cast<float>(full.height)}};
    }
    // Reduced texel i covers window pixels [f i, f i + f): sizes round up so that every pixel is covered.
    const PixelSize size{(full.width + reduction - 1) / reduction, (full.height + reduction - 1) / reduction};
    const std::size_t level = reduction == 2 ? 0 : reduction == 4 ? 1 : 2;
    ColorTarget& reduced = reduced_[level];
    ColorTarget& scratch = scratch_[level];
    if (!reduced.ensure(size) || !scratch.ensure(size)) {
        return Error{"the RGBA16F targets of the blur behind glass are incomplete"};
    }
    // Each pass runs inside every region, in reduced texels, one more on each side for the bilinear reads at its
    // edges.
    const auto insideEachRegion = [&](const auto& pass) {
        for (const WindowRect& region : regions) {
            const int x0 = std::max(region.x / reduction - 1, 0), y0 = std::max(region.y / reduction - 1, 0);
            const int x1 = std::min((region.x + region.width + reduction - 1) / reduction + 1, size.width);
            const int y1 = std::min((region.y + region.height + reduction - 1) / reduction + 1, size.height);
            glScissor(x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0));
            pass();
        }
    };
    glEnable(GL_SCISSOR_TEST);
    // Each pass replaces what its target held: blended, the previous panel's or frame's blur would show through
    // wherever the content behind is not opaque.
    const bool blending = glIsEnabled(GL_BLEND);
    glDisable(GL_BLEND);

    glUseProgram(downsample.name());
    reduced.bind();
    bindPassSource(downsample, source);
    glUniform1i(downsample.uniform("uFactor"), reduction);
    insideEachRegion([] { glDrawArrays(GL_TRIANGLES, 0, 3); });

    glUseProgram(blur.name());
    const float sigma = reducedSigma(sigmaPixels, reduction);
    insideEachRegion([&] { blurPass(blur, reduced, scratch, {1.0f, 0.0f}, sigma); });
    insideEachRegion([&] { blurPass(blur, scratch, reduced, {0.0f, 1.0f}, sigma); });
    glDisable(GL_SCISSOR_TEST);
    if (blending) glEnable(GL_BLEND);
    const float texelPixels = static_cast<float>(reduction);
    return BlurredBackdrop{reduced.texture(), {1.0f / (texelPixels * static_cast<float>(size.width)),
                                               1.0f / (texelPixels * static_cast<float>(size.height))}};
}

}  // namespace glint::gl
