// The veil of adaptive glass (variant="regular"): the C++ choice (runtime/drawing/render/src/glass_veil.h) against a
// search for the least veil that reaches 4.6:1 (4.5:1 and room for rounding), and the shader against that search, by the glass it draws over flat
// backdrops (white, black, mid-grey) and a patch of a photograph, under light and dark text, in a room that is black
// so that all the glass shows is what passes through it.
#include <glint/Color.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "render/src/glass_veil.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace glint {
namespace {

constexpr double kTarget = kGlassContrast;  // what the veil aims at
constexpr double kLegible = 4.5;            // what the glass as drawn must reach

double contrast(double a, double b) { return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05); }

// The least veil, by bisection in double, over both tones: the glass's luminance is reflected + (1 - a) * through +
// a * throughput * tone, and the least a of either tone at which its contrast with the text reaches the target.
// -1 where neither tone reaches it.
struct SearchedVeil {
    double tone = 0.0, amount = -1.0;
};
SearchedVeil searchLeastVeil(double reflected, double through, double throughput, double text) {
    SearchedVeil best;
    for (const double tone : {0.0, 1.0}) {
        const auto glass = [&](double a) { return reflected + (1.0 - a) * through + a * throughput * tone; };
        const bool legible = contrast(glass(0.0), text) >= kTarget;
        if (!legible && contrast(glass(1.0), text) < kTarget) continue;
        double low = 0.0, high = legible ? 0.0 : 1.0;
        for (int step = 0; step < 60 && high > 0.0; ++step) {
            const double middle = 0.5 * (low + high);
            (contrast(glass(middle), text) >= kTarget ? high : low) = middle;
        }
        if (best.amount < 0.0 || high < best.amount) best = {tone, high};
    }
    return best;
}

TEST(GlassVeil, TheChoiceIsTheLeastVeilASearchFinds) {
    double largest = 0.0;
    int veiled = 0, cases = 0;
    for (const double text : {0.0, 0.02, 0.1, 0.17, 0.19, 0.4, 0.7, 1.0}) {
        for (const double behind : {0.0, 0.01, 0.05, 0.18, 0.3, 0.5, 0.8, 1.0, 1.6}) {
            for (const double reflected : {0.0, 0.003, 0.02}) {
                const double throughput = 0.96;
                const SearchedVeil searched = searchLeastVeil(reflected, throughput * behind, throughput, text);
                const GlassVeil chosen =
                    adaptiveVeil(static_cast<float>(reflected), static_cast<float>(throughput * behind),
                                 static_cast<float>(throughput), static_cast<float>(text), static_cast<float>(kTarget));
                ++cases;
                if (searched.amount < 0.0) {
                    // Nothing reaches the target: the choice veils fully, with the tone that comes nearer.
                    EXPECT_EQ(chosen.amount, 1.0f) << "text " << text << " behind " << behind << " reflected " << reflected;
                    continue;
                }
                if (searched.amount > 0.0) {
                    ++veiled;  // which way an unveiled glass would have gone is no matter
                    EXPECT_EQ(chosen.tone, searched.tone) << "text " << text << " behind " << behind;
                }
                EXPECT_NEAR(chosen.amount, searched.amount, 1e-5)
                    << "text " << text << " behind " << behind << " reflected " << reflected;
                largest = std::max(largest, std::abs(chosen.amount - searched.amount));
            }
        }
    }
    std::printf("%d cases, %d veiled: largest difference from the searched least veil %.2e (bound 1e-6)\n", cases,
                veiled, largest);
    EXPECT_GT(veiled, 20);
    EXPECT_LT(largest, 1e-6);  // float rounding of a ratio
}

double decodeSrgb(int code) {
    const double c = code / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The mean relative luminance of `image` over [x0, x1) x [y0, y1).
double meanLuminance(const Rgba8Image& image, int x0, int y0, int x1, int y1) {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const Rgba8 p = image.at(x, y);
            sum += 0.2126 * decodeSrgb(p.r) + 0.7152 * decodeSrgb(p.g) + 0.0722 * decodeSrgb(p.b);
        }
    }
    return sum / ((x1 - x0) * (y1 - y0));
}

glm::vec3 parseHex(const std::string& hex) {
    const auto channel = [&](int i) { return static_cast<float>(std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16)) / 255.0f; };
    return {channel(0), channel(1), channel(2)};
}

double luminanceOf(glm::vec3 linear) { return 0.2126 * linear.r + 0.7152 * linear.g + 0.0722 * linear.b; }

// A 240x160 liquid-glass panel (frost 0, no dispersion) at (40, 30) over `backdrop` (a container's flat fill, or
// the photograph), carrying a caption in `text` made transparent (its alpha 00), so that the glass veils itself for
// it and nothing covers the glass; `variant` "none" is the glass as its material has it. Its flat middle, 30 pixels
// inside its edge, is measured.
constexpr int kPanelX0 = 40, kPanelY0 = 30, kPanelX1 = 280, kPanelY1 = 190;
constexpr int kX0 = 70, kY0 = 60, kX1 = 250, kY1 = 160;

Rgba8Image frameOf(const std::string& backdrop, const std::string& text, const std::string& variant, bool glass,
                   const std::string& name) {
    const bool photo = backdrop == "photo";
    const std::string fill = photo ? "" : " background=\"" + backdrop + "\"";
    const std::string picture =
        photo ? "<image src=\"" + test::sourcePath("samples/control-centre/sunset.png") + "\" width=\"fill\" height=\"fill\"/>"
              : "";
    const std::string panel =
        glass ? "<glass-panel variant=\"" + variant + "\" material=\"liquid-glass\" frost=\"0\" dispersion=\"0\" "
                "width=\"240\" height=\"160\" corner-radius=\"30\"><column width=\"fill\" padding=\"30\" align=\"center\">"
                "<label text=\"Caption\" font-size=\"12\" color=\"" + text + "00\"/></column></glass-panel>"
              : "";
    const std::string markup = "<ui width=\"320\" height=\"220\" dither=\"false\" bloom=\"0\" background=\"#000\">"
                               "<lighting tone-mapping=\"clamp\"/><stack width=\"fill\" height=\"fill\" align=\"center\"" +
                               fill + ">" + picture + panel + "</stack></ui>";
    HeadlessScene scene = test::openHeadlessScene(markup, name + ".xml");
    if (!scene.ready()) return {};
    RadianceImage black(64, 32);
    for (int y = 0; y < black.height(); ++y) {
        for (int x = 0; x < black.width(); ++x) black.at(x, y) = glm::vec3(0.0f);
    }
    scene.lighting->submit(black.view(), Orientation{});
    Rgba8Image image = test::drawOnce(scene);
    if (!image.empty()) writePng(image, test::outputPath("render/glass-veil-" + name + ".png"));
    return image;
}

TEST(GlassVeil, RegularGlassDrawsTheLeastVeilThatBringsItsTextTo4p5) {
    // What the glass passes of what is behind it, 1 - F at the middle: measured on white, where nothing is veiled
    // for dark text.
    const Rgba8Image plainWhite = frameOf("#ffffff", "#ffffff", "none", true, "white-plain");
    ASSERT_FALSE(plainWhite.empty());
    const double throughput = meanLuminance(plainWhite, kX0, kY0, kX1, kY1);
    std::printf("the glass passes %.4f of a white backdrop\n", throughput);
    EXPECT_NEAR(throughput, 0.96, 0.01);  // Schlick's F0 of 4% reflected away

    struct Case {
        const char* backdrop;
        const char* text;
        const char* name;
    };
    const Case cases[] = {{"#ffffff", "#ffffff", "white-light-text"}, {"#000000", "#ffffff", "black-light-text"},
                          {"#777777", "#ffffff", "grey-light-text"},  {"photo", "#ffffff", "photo-light-text"},
                          {"#ffffff", "#333333", "white-dark-text"},  {"#000000", "#333333", "black-dark-text"},
                          {"#777777", "#333333", "grey-dark-text"},   {"photo", "#333333", "photo-dark-text"}};
    double largest = 0.0, lowestVeiledContrast = 1e9, highestVeiledContrast = 0.0;
    for (const Case& c : cases) {
        const Rgba8Image behind = frameOf(c.backdrop, c.text, "none", false, std::string(c.name) + "-behind");
        const Rgba8Image drawn = frameOf(c.backdrop, c.text, "regular", true, c.name);
        ASSERT_FALSE(behind.empty() || drawn.empty());
        // The veil is chosen for the mean under the whole panel; the middle measured shows its own part of it.
        const double backdrop = meanLuminance(behind, kPanelX0, kPanelY0, kPanelX1, kPanelY1);
        const double middle = meanLuminance(behind, kX0, kY0, kX1, kY1);
        const double text = luminanceOf(srgbToLinear(parseHex(c.text)));
        const SearchedVeil least = searchLeastVeil(0.0, throughput * backdrop, throughput, text);
        const double predicted = throughput * ((1.0 - least.amount) * middle + least.amount * least.tone);
        const double measured = meanLuminance(drawn, kX0, kY0, kX1, kY1);
        // The glass as drawn over the whole panel, by the measured middle and what the panel has that it has not.
        const double ratio = contrast(measured + throughput * (1.0 - least.amount) * (backdrop - middle), text);
        std::printf("%-17s backdrop %.4f (middle %.4f) text %.4f: least veil %.4f toward %s, glass %.4f (searched "
                    "%.4f), contrast %.3f:1\n",
                    c.name, backdrop, middle, text, least.amount, least.tone > 0.5 ? "white" : "black", measured,
                    predicted, ratio);
        largest = std::max(largest, std::abs(measured - predicted));
        EXPECT_GE(ratio, kLegible) << c.name;
        if (least.amount > 0.0) {
            lowestVeiledContrast = std::min(lowestVeiledContrast, ratio);
            highestVeiledContrast = std::max(highestVeiledContrast, ratio);
        }
    }
    std::printf("largest difference from the searched glass luminance %.4f (bound 0.005); veiled glass at %.3f:1 to "
                "%.3f:1\n",
                largest, lowestVeiledContrast, highestVeiledContrast);
    EXPECT_LT(largest, 0.005);  // 3x the 0.0015 reached
    EXPECT_LT(highestVeiledContrast, kTarget * 1.02);  // the least veil, not a darker one
}

}  // namespace
}  // namespace glint
