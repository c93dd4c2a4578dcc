// The bloom chain's numbers, read back from its quarter-resolution result: only light above the threshold
// glows, the glow keeps the hue of what glows, spreads evenly and falls off with distance, and carries the
// light each of its four levels was given (the downsampling filters keep energy; each level adds its own copy).
#include <glint/RenderBackend.h>

#include "render/src/bloom.h"
#include "float_texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {
namespace {

using testing::FloatImage;
using testing::Texel;

constexpr int kSize = 512;            // the scene, square; the glow is read at a quarter of it
constexpr int kQuarter = kSize / 4;
constexpr int kLevels = 4;            // gl::Bloom's chain

class BloomTest : public ::testing::Test {
protected:
    void SetUp() override {
        Result<std::unique_ptr<RenderBackend>> created = createHeadlessBackend({8, 8});
        ASSERT_TRUE(created) << created.error();
        backend = std::move(created).value();
        Result<std::unique_ptr<gl::Bloom>> made = gl::Bloom::create();
        ASSERT_TRUE(made) << made.error();
        bloom = std::move(made).value();
        ASSERT_TRUE(scene.ensure({kSize, kSize}));
        glGenVertexArrays(1, &vertexArray);
        glBindVertexArray(vertexArray);
    }
    void TearDown() override {
        if (vertexArray != 0) glDeleteVertexArrays(1, &vertexArray);
    }

    // A scene of `background` (kSize high, `width` wide) with a square of `light`, side `side`, its lower left
    // corner at `corner`.
    static FloatImage sceneWith(Texel background, Texel light, int side, int cornerX, int cornerY, int width = kSize) {
        FloatImage image{width, kSize, std::vector<Texel>(static_cast<std::size_t>(width) * kSize, background)};
        for (int y = cornerY; y < cornerY + side; ++y) {
            for (int x = cornerX; x < cornerX + side; ++x) image.at(x, y) = light;
        }
        return image;
    }

    // The chain drawn from `image` (again only inside `changed`, when given), read back.
    FloatImage glowOf(const FloatImage& image, const std::optional<std::vector<gl::WindowRect>>& changed = std::nullopt,
                      std::optional<std::vector<gl::WindowRect>>* reached = nullptr) {
        EXPECT_TRUE(scene.ensure({image.width, image.height}));
        testing::upload(scene.texture(), image);
        Result<std::optional<std::vector<gl::WindowRect>>> drawn = bloom->draw(scene, changed);
        EXPECT_TRUE(drawn) << drawn.error();
        if (drawn && reached) *reached = drawn.value();
        FloatImage glow = testing::readBack(bloom->texture(), (image.width + 3) / 4, (image.height + 3) / 4);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return glow;
    }

    // The glow of a square of `light` (side `side`) centred on the middle of a scene of `background`.
    FloatImage glowOf(Texel background, Texel light, int side) {
        return glowOf(sceneWith(background, light, side, (kSize - side) / 2, (kSize - side) / 2));
    }

    std::unique_ptr<RenderBackend> backend;
    std::unique_ptr<gl::Bloom> bloom;
    gl::ColorTarget scene;
    GLuint vertexArray = 0;
};

TEST_F(BloomTest, NothingAtOrBelowTheThresholdGlows) {
    const FloatImage glow = glowOf({0.9f, 0.9f, 0.9f, 1.0f}, {1.0f, 0.6f, 0.2f, 1.0f}, 32);
    float largest = 0.0f;
    for (const Texel& t : glow.texels) largest = std::max({largest, t.r, t.g, t.b});
    std::printf("largest glow of a frame that never exceeds 1.0: %.2e\n", largest);
    EXPECT_EQ(largest, 0.0f);
}

TEST_F(BloomTest, GlowKeepsTheHueSpreadsEvenlyFallsOffAndCarriesEveryLevelsLight) {
    // Red 5 and green 0.5: the brightest channel exceeds the threshold of 1 by 4, so 4/5 of the light glows.
    const Texel light{5.0f, 0.5f, 0.0f, 1.0f};
    constexpr int kSide = 8;
    const FloatImage glow = glowOf({0.0f, 0.0f, 0.0f, 0.0f}, light, kSide);

    double red = 0.0, worstHue = 0.0, blue = 0.0;
    for (const Texel& t : glow.texels) {
        red += t.r;
        blue += std::abs(t.b);
        if (t.r > 1e-4f) worstHue = std::max(worstHue, std::abs(static_cast<double>(t.g) / t.r - 0.1));
    }
    // Each level holds the glowing light once (a quarter texel is 16 pixels), and the levels are summed.
    const double glowing = kSide * kSide * (light.r * 4.0 / 5.0);
    const double carried = red * 16.0 / (kLevels * glowing);
    std::printf("glow carries %.4f of the light of %d levels; green / red off 0.1 by at most %.2e\n", carried,
                kLevels, worstHue);
    EXPECT_NEAR(carried, 1.0, 0.01);
    // The levels are RGBA16F (11-bit significands, 5e-4 apart), rounded again by each of the chain's passes.
    EXPECT_LT(worstHue, 5e-3);
    EXPECT_EQ(blue, 0.0);

    // The light sits on the corner of four quarter texels: the glow mirrors about the middle both ways.
    double worstMirror = 0.0;
    for (int y = 0; y < kQuarter; ++y) {
        for (int x = 0; x < kQuarter / 2; ++x) {
            const float here = glow.at(x, y).r, mirrored = glow.at(kQuarter - 1 - x, y).r,
                        transposed = glow.at(y, x).r;
            worstMirror = std::max({worstMirror, static_cast<double>(std::abs(here - mirrored)),
                                    static_cast<double>(std::abs(here - transposed))});
        }
    }
    const float peak = glow.at(kQuarter / 2, kQuarter / 2).r;
    std::printf("peak %.4f; largest difference from its mirror images %.2e\n", peak, worstMirror);
    EXPECT_LT(worstMirror, 1e-3 * peak);

    // Along the row through the middle it never grows going outward, and reaches well beyond the light.
    std::printf("glow along the middle row, quarter texels from the light:");
    for (int d = 0; d < kQuarter / 2; ++d) {
        const float here = glow.at(kQuarter / 2 + d, kQuarter / 2).r;
        if (d % 4 == 0) std::printf(" %d: %.4f", d, here);
        if (d > 0) {
            EXPECT_LE(here, glow.at(kQuarter / 2 + d - 1, kQuarter / 2).r * (1.0f + 1e-3f)) << "at " << d;
        }
    }
    std::printf("\n");
    // 12 quarter texels is 48 pixels, six times the light's side: the smaller levels carry the glow out there.
    EXPECT_GT(glow.at(kQuarter / 2 + 12, kQuarter / 2).r, 1e-3f * peak);
}

// renderIfChanged's case: the scene changed in two places far apart (a light moved, another dimmed), the chain
// is drawn again only where those reach, and must give what drawing it whole gives, to the bit; the parts it
// reports must hold every pixel whose glow differs from the frame before.
TEST_F(BloomTest, DrawnAgainWhereTheSceneChangedItIsTheWholeChain) {
    constexpr int kWide = 2 * kSize;
    const Texel dark{0.05f, 0.05f, 0.05f, 1.0f}, light{6.0f, 3.0f, 1.0f, 1.0f}, dim{2.0f, 2.0f, 2.0f, 1.0f};
    FloatImage before = sceneWith(dark, light, 6, 100, 140, kWide), after = sceneWith(dark, light, 6, 124, 150, kWide);
    for (int y = 400; y < 404; ++y) {
        for (int x = 920; x < 924; ++x) before.at(x, y) = light, after.at(x, y) = dim;
    }
    const FloatImage whole = glowOf(after);
    const FloatImage old = glowOf(before);
    std::optional<std::vector<gl::WindowRect>> reached;
    const std::vector<gl::WindowRect> changes = {{100, 140, 30, 16}, {920, 400, 4, 4}};
    const FloatImage redrawn = glowOf(after, changes, &reached);
    ASSERT_TRUE(reached);

    int differing = 0, outside = 0, changedTexels = 0;
    for (int y = 0; y < redrawn.height; ++y) {
        for (int x = 0; x < redrawn.width; ++x) {
            const Texel a = redrawn.at(x, y), b = whole.at(x, y);
            if (a.r != b.r || a.g != b.g || a.b != b.b) ++differing;
            const Texel c = old.at(x, y);
            if (c.r == b.r && c.g == b.g && c.b == b.b) continue;
            ++changedTexels;
            // Texel (x, y) covers pixels 4x..4x+3 each way.
            const bool inside = std::any_of(reached->begin(), reached->end(), [&](const gl::WindowRect& r) {
                return 4 * x >= r.x && 4 * x + 4 <= r.x + r.width && 4 * y >= r.y && 4 * y + 4 <= r.y + r.height;
            });
            if (!inside) ++outside;
        }
    }
    long reachedArea = 0;
    for (const gl::WindowRect& r : *reached) reachedArea += static_cast<long>(r.width) * r.height;
    std::printf("a light moved and one dimmed: %d quarter texels of the glow changed, %d of them outside the %zu "
                "reported parts (%.1f%% of the frame); %d differ from the whole chain\n",
                changedTexels, outside, reached->size(), 100.0 * static_cast<double>(reachedArea) / (kWide * kSize), differing);
    EXPECT_GT(changedTexels, 0);
    EXPECT_EQ(outside, 0);
    EXPECT_EQ(differing, 0);
    // The reach stays local: the chain's filters reach about 180 pixels, the rounding at each of its eight
    // passes a texel of that pass more; 256 pixels is eight texels of the smallest level.
    for (std::size_t i = 0; i < changes.size(); ++i) {
        bool near = false;
        for (const gl::WindowRect& r : *reached) {
            near = near || (r.x >= changes[i].x - 256 && r.x + r.width <= changes[i].x + changes[i].width + 256 &&
                            r.y >= changes[i].y - 256 && r.y + r.height <= changes[i].y + changes[i].height + 256);
        }
        EXPECT_TRUE(near) << "change " << i;
    }
    EXPECT_EQ(reached->size(), 2u) << "two changes this far apart glow apart";
    EXPECT_LT(reachedArea, static_cast<long>(kWide) * kSize / 2);
}

}  // namespace
}  // namespace glint
