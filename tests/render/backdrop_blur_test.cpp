// The blur behind glass against the Gaussian it stands for: a bright quadrant with a sharp corner, blurred on the
// GL path (reduced, blurred, read back bilinearly as the glass shader reads it), compared at every window pixel
// with the product of two Gaussian edge profiles, the exact blur of that corner.
#include <glint/RenderBackend.h>

#include "render/src/blur.h"
#include "float_texture.h"
#include "reached_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace glint {
namespace {

constexpr int kWidth = 320, kHeight = 256;
constexpr int kCornerX = 150, kCornerY = 120;  // pixels x >= kCornerX and y >= kCornerY are 1, the rest 0

using testing::FloatImage;
using testing::Texel;

// Bilinear read of an RGBA32F image at texture coordinate uv, clamped at the edges as GL reads it.
float bilinearRed(const FloatImage& image, float u, float v) {
    const int width = image.width, height = image.height;
    const float x = u * static_cast<float>(width) - 0.5f, y = v * static_cast<float>(height) - 0.5f;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
    const auto at = [&](int xi, int yi) {
        xi = std::clamp(xi, 0, width - 1);
        yi = std::clamp(yi, 0, height - 1);
        return image.at(xi, yi).r;
    };
    return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
           fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

// The fraction of a Gaussian of `sigma` centred on pixel centre c that falls on pixels >= edge.
float edgeProfile(float centre, float edge, float sigma) {
    if (sigma <= 0.0f) return centre >= edge ? 1.0f : 0.0f;
    return 0.5f * std::erfc((edge - centre) / (sigma * std::sqrt(2.0f)));
}

struct BlurError {
    float largest = 0.0f, mean = 0.0f;
};

BlurError blurCorner(float sigma, bool coarser = false) {
    gl::ColorTarget backdrop;
    EXPECT_TRUE(backdrop.ensure({kWidth, kHeight}));
    FloatImage corner{kWidth, kHeight, std::vector<Texel>(static_cast<std::size_t>(kWidth) * kHeight, Texel{0, 0, 0, 0})};
    for (int y = kCornerY; y < kHeight; ++y) {
        for (int x = kCornerX; x < kWidth; ++x) corner.at(x, y) = {1, 1, 1, 1};
    }
    testing::upload(backdrop.texture(), corner);

    Result<gl::Program> downsample = gl::buildProgram("fullscreen.vert.glsl", "box_downsample.frag.glsl");
    Result<gl::Program> blur = gl::buildProgram("fullscreen.vert.glsl", "blur.frag.glsl");
    EXPECT_TRUE(downsample && blur);
    if (!downsample || !blur) return {1.0f, 1.0f};
    GLuint vertexArray = 0;
    glGenVertexArrays(1, &vertexArray);
    glBindVertexArray(vertexArray);
    gl::BackdropBlur backdropBlur;
    const gl::WindowRect region{0, 0, kWidth, kHeight};
    const int reduction = gl::BackdropBlur::reductionFor(sigma, coarser);
    Result<gl::BlurredBackdrop> blurred =
        backdropBlur.blur(backdrop, {region}, sigma, reduction, downsample.value(), blur.value());
    EXPECT_TRUE(blurred) << blurred.error();
    if (!blurred) return {1.0f, 1.0f};

    const FloatImage result = testing::readBack(blurred.value().texture, (kWidth + reduction - 1) / reduction,
                                                (kHeight + reduction - 1) / reduction);
    glDeleteVertexArrays(1, &vertexArray);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    // Away from the image's edges, where the blur would read beyond the content.
    const int margin = static_cast<int>(std::ceil(3.0f * sigma)) + 2 * reduction;
    // Below half a pixel the backdrop is read as it is (BackdropBlur::reductionFor).
    const float expectedSigma = reduction == 1 ? 0.0f : sigma;
    BlurError error;
    double sum = 0.0;
    int count = 0;
    for (int y = margin; y < kHeight - margin; ++y) {
        for (int x = margin; x < kWidth - margin; ++x) {
            const float cx = static_cast<float>(x) + 0.5f, cy = static_cast<float>(y) + 0.5f;
            const float expected = edgeProfile(cx, kCornerX, expectedSigma) * edgeProfile(cy, kCornerY, expectedSigma);
            const float got = bilinearRed(result, cx * blurred.value().uvPerPixel.x, cy * blurred.value().uvPerPixel.y);
            const float difference = std::abs(got - expected);
            error.largest = std::max(error.largest, difference);
            sum += difference;
            ++count;
        }
    }
    error.mean = static_cast<float>(sum / std::max(count, 1));
    return error;
}

// Sigmas of each reduction: none (clear glass reads the backdrop itself), by 2, and by 4 (frost 0.45 and 1).
TEST(BackdropBlur, MatchesTheGaussianOfItsSigmaAtEveryReduction) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    for (const float sigma : {0.3f, 3.0f, 6.0f, 10.8f, 24.0f}) {
        const BlurError error = blurCorner(sigma);
        std::printf("sigma %5.1f px, reduced by %d: largest difference %.4f, mean %.5f (of a step of 1)\n", sigma,
                    gl::BackdropBlur::reductionFor(sigma), error.largest, error.mean);
        // A step of 1 is 255 levels on a white-on-black edge: 2% is 5/255 there, and far less on real content.
        EXPECT_LT(error.largest, 0.02f) << "sigma " << sigma;
        EXPECT_LT(error.mean, 0.002f) << "sigma " << sigma;
    }
}

// The frame budget's coarser blur (GlassStep::LowerBlurResolution) reduces twice as far: by 4 and by 8. It is a
// cheaper look, not the same one: where the box and the bilinear reads come near the sigma asked for, their shape
// shows (at 3 pixels reduced by 4, up to 7.5% of a sharp white-on-black step, 19/255, at the corner). Bounded at
// test::kReachedMargin times what it reached.
TEST(BackdropBlur, TheCoarserBlurOfTheFrameBudgetStaysNearTheGaussianOfItsSigma) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    struct Reached {
        float sigma, largest, mean;
    };
    for (const Reached reached : {Reached{3.0f, 0.0751f, 0.00159f}, Reached{6.0f, 0.0132f, 0.00066f},
                                  Reached{10.8f, 0.0233f, 0.00177f}, Reached{24.0f, 0.0042f, 0.00098f}}) {
        const BlurError error = blurCorner(reached.sigma, true);
        std::printf("coarser: sigma %5.1f px, reduced by %d: largest difference %.4f, mean %.5f (of a step of 1)\n",
                    reached.sigma, gl::BackdropBlur::reductionFor(reached.sigma, true), error.largest, error.mean);
        EXPECT_LT(error.largest, test::boundForReached(reached.largest)) << "sigma " << reached.sigma;
        EXPECT_LT(error.mean, test::boundForReached(reached.mean)) << "sigma " << reached.sigma;
    }
}

// The taps the shader reads: weights that sum to 1 and spread the light by sigma^2, read at offsets between
// the two texels of each pair. A pair tap at offset o gives texel i the weight (i + 1 - o) and texel i + 1 the
// weight (o - i) of the pair's sum, so the taps stand for the sampled Gaussian texel by texel.
TEST(GaussianTaps, StandForTheSampledGaussianTexelByTexel) {
    EXPECT_EQ(gl::gaussianTaps(0.3f).pairs, 0);  // below half a texel the source is read as it is
    EXPECT_FLOAT_EQ(gl::gaussianTaps(0.3f).centreWeight, 1.0f);
    for (const float sigma : {0.5f, 1.0f, 2.65f, 6.0f, 16.0f, 30.0f}) {
        const gl::GaussianTaps taps = gl::gaussianTaps(sigma);
        ASSERT_LE(taps.pairs, gl::GaussianTaps::kMaxPairs);
        std::vector<double> texel(2 * gl::GaussianTaps::kMaxPairs + 2, 0.0);  // one side, from the centre
        texel[0] = taps.centreWeight;
        double total = taps.centreWeight;
        for (int k = 0; k < taps.pairs; ++k) {
            const int i = 2 * k + 1;
            const double offset = taps.offsets[static_cast<std::size_t>(k)], weight = taps.weights[static_cast<std::size_t>(k)];
            ASSERT_GE(offset, i);
            ASSERT_LE(offset, i + 1);
            texel[static_cast<std::size_t>(i)] += weight * (i + 1 - offset);
            texel[static_cast<std::size_t>(i + 1)] += weight * (offset - i);
            total += 2.0 * weight;
        }
        EXPECT_NEAR(total, 1.0, 1e-6) << "sigma " << sigma;
        double largest = 0.0;
        for (std::size_t i = 0; i < texel.size(); ++i) {
            const double gaussian = std::exp(-double(i * i) / (2.0 * sigma * sigma)) * taps.centreWeight;
            // Beyond 3 sigma (or the 48-texel cap) the Gaussian is cut off and the rest renormalised.
            if (static_cast<int>(i) <= 2 * taps.pairs) largest = std::max(largest, std::abs(texel[i] - gaussian));
        }
        std::printf("sigma %5.2f texels: %2d pairs, largest weight difference from the sampled Gaussian %.2e\n", sigma,
                    taps.pairs, largest);
        EXPECT_LT(largest, 1e-6) << "sigma " << sigma;
    }
}

}  // namespace
}  // namespace glint
