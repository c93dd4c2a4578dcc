// The veil of adaptive glass (variant="regular", and "tinted" toward shades of its tint): the C++ choice (runtime/drawing/render/src/glass_veil.h) against a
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

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

namespace glint {
namespace {

constexpr double kTarget = kGlassContrast;  // what the veil aims at
constexpr double kLegible = 4.5;            // what the glass as drawn must reach

double contrast(double a, double b) { return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05); }

// The least veil, by bisection in double, over both tones (luminances, black and white unless given): the glass's
// luminance is reflected + (1 - a) * through + a * throughput * tone, and the least a of either tone at which its
// contrast with the text reaches the target. -1 where neither tone reaches it.
struct SearchedVeil {
    double tone = 0.0, amount = -1.0;
};
SearchedVeil searchLeastVeil(double reflected, double through, double throughput, double text,
                             std::initializer_list<double> tones = {0.0, 1.0}) {
    SearchedVeil best;
    for (const double tone : tones) {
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

// Tinted glass: the least veil toward the tint's deep or pale shade where either reaches the target, else toward
// black or white, for tints from dark to white.
TEST(GlassVeil, TintedGlassVeilsTowardTheShadeOfItsTintASearchFinds) {
    double largest = 0.0;
    int shaded = 0, fallen = 0;
    for (const double tint : {0.02, 0.169, 0.4, 0.7, 1.0}) {
        const VeilTones tones = tintShades(static_cast<float>(tint));
        EXPECT_NEAR(tones.dark, kDeepShade * tint, 1e-6);
        EXPECT_NEAR(tones.light, tint + kPaleShade * (1.0 - tint), 1e-6);
        for (const double text : {0.0, 0.02, 0.1, 0.19, 0.4, 1.0}) {
            for (const double behind : {0.0, 0.05, 0.3, 0.8, 1.0}) {
                const double throughput = 0.96, through = throughput * (0.5 * behind + 0.5 * tint);
                SearchedVeil searched = searchLeastVeil(0.0, through, throughput, text, {tones.dark, tones.light});
                const bool byShade = searched.amount >= 0.0;
                if (!byShade) searched = searchLeastVeil(0.0, through, throughput, text);
                const GlassVeil chosen = adaptiveVeil(0.0f, static_cast<float>(through), static_cast<float>(throughput),
                                                      static_cast<float>(text), static_cast<float>(kTarget), tones);
                if (searched.amount <= 0.0) continue;  // unveiled, or nothing reaches: the test above holds those
                const double chosenTone = chosen.shaded ? (chosen.tone == 0.0f ? tones.dark : tones.light) : chosen.tone;
                // A white tint's pale shade is white itself: which of the two the choice names is no matter.
                const bool shadeIsTone = (chosen.tone == 0.0f ? tones.dark : tones.light) == chosen.tone;
                if (!shadeIsTone) {
                    EXPECT_EQ(chosen.shaded, byShade) << "tint " << tint << " text " << text << " behind " << behind;
                }
                EXPECT_NEAR(chosenTone, searched.tone, 1e-6) << "tint " << tint << " text " << text;
                EXPECT_NEAR(chosen.amount, searched.amount, 1e-5) << "tint " << tint << " text " << text;
                const double drawn = (1.0 - chosen.amount) * through + chosen.amount * throughput * chosenTone;
                EXPECT_GE(contrast(drawn, text), kTarget - 1e-4) << "tint " << tint << " text " << text;
                largest = std::max(largest, std::abs(chosen.amount - searched.amount));
                (byShade ? shaded : fallen) += 1;
            }
        }
    }
    std::printf("%d veiled toward the tint's shade, %d toward black or white: largest difference from the searched "
                "least veil %.2e (bound 1e-6)\n",
                shaded, fallen, largest);
    EXPECT_GT(shaded, 20);
    EXPECT_GT(fallen, 0);  // a pale tint under white text, a dark one under dark text
    EXPECT_LT(largest, 1e-6);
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
                   const std::string& name, const std::string& tint = "") {
    const bool photo = backdrop == "photo";
    const std::string fill = photo ? "" : " background=\"" + backdrop + "\"";
    const std::string picture =
        photo ? "<image src=\"" + test::sourcePath("samples/control-centre/sunset.png") + "\" width=\"fill\" height=\"fill\"/>"
              : "";
    const std::string panel =
        glass ? "<glass-panel variant=\"" + variant + "\"" + (tint.empty() ? "" : " tint=\"" + tint + "\"") + " material=\"liquid-glass\" frost=\"0\" dispersion=\"0\" "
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

// The mean linear colour of `image` over [x0, x1) x [y0, y1).
glm::dvec3 meanColour(const Rgba8Image& image, int x0, int y0, int x1, int y1) {
    glm::dvec3 sum(0.0);
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const Rgba8 p = image.at(x, y);
            sum += glm::dvec3(decodeSrgb(p.r), decodeSrgb(p.g), decodeSrgb(p.b));
        }
    }
    return sum / double((x1 - x0) * (y1 - y0));
}

// The part of a linear colour's sum that is its strongest channel of the tint's: how deep its hue is.
double share(glm::dvec3 colour, int channel) { return colour[channel] / (colour.r + colour.g + colour.b); }

TEST(GlassVeil, TintedGlassDeepensTowardItsOwnShadeUntilItsTextReaches4p5) {
    const Rgba8Image plainWhite = frameOf("#ffffff", "#ffffff", "none", true, "white-plain");
    ASSERT_FALSE(plainWhite.empty());
    const double throughput = meanLuminance(plainWhite, kX0, kY0, kX1, kY1);
    struct Case {
        const char* backdrop;
        const char* text;
        const char* tint;
        int channel;  // the tint's strongest channel
        const char* name;
    };
    const Case cases[] = {{"#ffffff", "#ffffff", "#2f6fd8", 2, "tinted-blue-white"},
                          {"#c8d8ec", "#ffffff", "#2f6fd8", 2, "tinted-blue-sky"},
                          {"photo", "#ffffff", "#2f6fd8", 2, "tinted-blue-photo"},
                          {"#000000", "#1c1c1e", "#2f6fd8", 2, "tinted-blue-black-dark"},
                          {"#000000", "#1c1c1e", "#d8452f", 0, "tinted-red-black-dark"}};
    double largest = 0.0, lowest = 1e9, highest = 0.0;
    for (const Case& c : cases) {
        const Rgba8Image behind = frameOf(c.backdrop, c.text, "none", false, std::string(c.name) + "-behind");
        const Rgba8Image drawn = frameOf(c.backdrop, c.text, "tinted", true, c.name, c.tint);
        ASSERT_FALSE(behind.empty() || drawn.empty());
        const glm::vec3 tint = srgbToLinear(parseHex(c.tint));
        const double tintLuminance = luminanceOf(tint);
        const VeilTones tones = tintShades(static_cast<float>(tintLuminance));
        const double backdrop = meanLuminance(behind, kPanelX0, kPanelY0, kPanelX1, kPanelY1);
        const double middle = meanLuminance(behind, kX0, kY0, kX1, kY1);
        const double text = luminanceOf(srgbToLinear(parseHex(c.text)));
        // Half the light through is the tint's layer.
        const double through = throughput * (0.5 * backdrop + 0.5 * tintLuminance);
        const SearchedVeil least = searchLeastVeil(0.0, through, throughput, text, {tones.dark, tones.light});
        ASSERT_GT(least.amount, 0.0) << c.name << ": the tint's shade should reach the target and be needed";
        const double predicted =
            throughput * ((1.0 - least.amount) * (0.5 * middle + 0.5 * tintLuminance) + least.amount * least.tone);
        const double measured = meanLuminance(drawn, kX0, kY0, kX1, kY1);
        const double ratio = contrast(measured + throughput * (1.0 - least.amount) * 0.5 * (backdrop - middle), text);
        // The hue: the tint's strongest channel's share of the glass as drawn, against the share the least veil
        // toward black or white (as regular glass takes) would leave.
        const glm::dvec3 colour = meanColour(drawn, kX0, kY0, kX1, kY1);
        const SearchedVeil plain = searchLeastVeil(0.0, through, throughput, text);
        const glm::dvec3 unveiled = (1.0 - plain.amount) * (0.5 * meanColour(behind, kX0, kY0, kX1, kY1) +
                                                             0.5 * glm::dvec3(tint)) + plain.amount * plain.tone;
        std::printf("%-20s backdrop %.4f text %.4f: least veil %.4f toward %.4f, glass %.4f (searched %.4f), contrast "
                    "%.3f:1; channel %d share %.3f (toward black or white %.3f, the tint %.3f)\n",
                    c.name, backdrop, text, least.amount, least.tone, measured, predicted, ratio, c.channel,
                    share(colour, c.channel), share(unveiled, c.channel), share(glm::dvec3(tint), c.channel));
        largest = std::max(largest, std::abs(measured - predicted));
        lowest = std::min(lowest, ratio);
        highest = std::max(highest, ratio);
        EXPECT_GE(ratio, kLegible) << c.name;
        EXPECT_GT(share(colour, c.channel), share(unveiled, c.channel) + 0.015) << c.name << ": the veil should deepen the tint's hue";
    }
    std::printf("largest difference from the searched glass luminance %.4f (bound 0.005); tinted glass at %.3f:1 to "
                "%.3f:1\n",
                largest, lowest, highest);
    EXPECT_LT(largest, 0.005);  // 3x the 0.0018 reached
    EXPECT_LT(highest, kTarget * 1.02);
}

}  // namespace
}  // namespace glint
