// glint bake: runs the real program and reads back what it wrote (docs/lighting.md, "Baking to files").
// This binary links no Glint library, so it reads and writes Radiance .hdr files itself (flat and new-style RLE
// scanlines, decoded as OpenCV and Greg Ward's rgbe.c do: value = mantissa * 2^(exponent - 136)).
#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

using test::ProgramRun;
using test::runGlint;

struct Rgb {
    double r = 0, g = 0, b = 0;
};

struct HdrImage {
    int width = 0;
    int height = 0;
    std::vector<Rgb> pixels;
    const Rgb& at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
    }
};

Rgb decodeRgbe(const unsigned char* rgbe) {
    if (rgbe[3] == 0) return {};
    const double f = std::ldexp(1.0, rgbe[3] - 136);
    return {rgbe[0] * f, rgbe[1] * f, rgbe[2] * f};
}

// Reads a Radiance file; an empty image when it is not one.
HdrImage readHdr(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::string line;
    if (!std::getline(file, line) || line.rfind("#?", 0) != 0) return {};
    while (std::getline(file, line) && !line.empty()) {
    }
    HdrImage image;
    if (!std::getline(file, line) || std::sscanf(line.c_str(), "-Y %d +X %d", &image.height, &image.width) != 2)
        return {};
    image.pixels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
    std::vector<unsigned char> row(static_cast<std::size_t>(image.width) * 4);
    for (int y = 0; y < image.height; ++y) {
        unsigned char head[4] = {};
        if (!file.read(reinterpret_cast<char*>(head), 4)) return {};
        const bool rle = image.width >= 8 && image.width < 32768 && head[0] == 2 && head[1] == 2 && !(head[2] & 0x80);
        if (rle) {
            if (((head[2] << 8) | head[3]) != image.width) return {};
            for (int channel = 0; channel < 4; ++channel) {
                for (int x = 0; x < image.width;) {
                    const int count = file.get();
                    if (count <= 0) return {};
                    if (count > 128) {
                        const int value = file.get();
                        for (int i = 0; i < count - 128 && x < image.width; ++i, ++x) {
                            row[static_cast<std::size_t>(x) * 4 + static_cast<std::size_t>(channel)] =
                                static_cast<unsigned char>(value);
                        }
                    } else {
                        for (int i = 0; i < count && x < image.width; ++i, ++x) {
                            row[static_cast<std::size_t>(x) * 4 + static_cast<std::size_t>(channel)] =
                                static_cast<unsigned char>(file.get());
                        }
                    }
                }
            }
        } else {
            std::copy(head, head + 4, row.begin());
            if (!file.read(reinterpret_cast<char*>(row.data() + 4), static_cast<std::streamsize>(row.size() - 4)))
                return {};
        }
        for (int x = 0; x < image.width; ++x) {
            image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                         static_cast<std::size_t>(x)] = decodeRgbe(&row[static_cast<std::size_t>(x) * 4]);
        }
    }
    return file ? image : HdrImage{};
}

// Writes flat (uncompressed) RGBE scanlines; `radiance(x, y)` gives each pixel.
template <typename Radiance>
void writeHdr(const std::string& path, int width, int height, Radiance radiance) {
    std::ofstream file(path, std::ios::binary);
    file << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " << height << " +X " << width << "\n";
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const Rgb value = radiance(x, y);
            const double largest = std::max({value.r, value.g, value.b});
            unsigned char rgbe[4] = {0, 0, 0, 0};
            if (largest > 1e-32) {
                int exponent = 0;
                const double scale = std::frexp(largest, &exponent) * 256.0 / largest;
                rgbe[0] = static_cast<unsigned char>(value.r * scale);
                rgbe[1] = static_cast<unsigned char>(value.g * scale);
                rgbe[2] = static_cast<unsigned char>(value.b * scale);
                rgbe[3] = static_cast<unsigned char>(exponent + 128);
            }
            file.write(reinterpret_cast<const char*>(rgbe), 4);
        }
    }
}

// A fresh, empty output folder for one test.
std::string freshDirectory(const std::string& name) {
    const fs::path directory = fs::path(test::outputPath("cli/bake/" + name + "/x")).parent_path();
    fs::remove_all(directory);
    fs::create_directories(directory);
    return directory.string();
}

// The largest relative difference of any texel's channel from `expected`.
double worstRelativeError(const HdrImage& image, const Rgb& expected) {
    double worst = 0.0;
    for (const Rgb& p : image.pixels) {
        worst = std::max({worst, std::abs(p.r - expected.r) / expected.r, std::abs(p.g - expected.g) / expected.g,
                          std::abs(p.b - expected.b) / expected.b});
    }
    return worst;
}

// sh9.txt: nine lines of three numbers each; an empty vector when it is not that.
std::vector<Rgb> readSh9(const std::string& path) {
    std::ifstream file(path);
    std::vector<Rgb> lines;
    std::string line;
    while (std::getline(file, line)) {
        std::istringstream fields(line);
        Rgb value;
        std::string extra;
        if (!(fields >> value.r >> value.g >> value.b) || (fields >> extra)) return {};
        lines.push_back(value);
    }
    return lines.size() == 9 ? lines : std::vector<Rgb>{};
}

TEST(CliBake, WritesEveryMapAtItsSize) {
    const std::string out = freshDirectory("default") + "/maps";  // not there yet: bake creates it
    const ProgramRun run = runGlint("bake default -o " + out + " --size 128x64");
    std::printf("%s", run.output.c_str());
    ASSERT_EQ(run.exitCode, 0) << run.output;
    struct Expected {
        const char* name;
        int width, height;
    };
    const Expected expected[] = {{"reflection.hdr", 128, 64}, {"diffuse.hdr", 64, 32},     {"diffuse-sh9.hdr", 64, 32},
                                 {"dcm-approx.hdr", 64, 32},  {"specular-0.hdr", 128, 64}, {"specular-1.hdr", 64, 32},
                                 {"specular-2.hdr", 32, 16},  {"specular-3.hdr", 16, 8},   {"specular-4.hdr", 8, 4}};
    for (const Expected& e : expected) {
        const HdrImage image = readHdr(out + "/" + e.name);
        EXPECT_EQ(image.width, e.width) << e.name;
        EXPECT_EQ(image.height, e.height) << e.name;
    }
    EXPECT_FALSE(fs::exists(out + "/specular-5.hdr"));
    EXPECT_EQ(readSh9(out + "/sh9.txt").size(), 9u) << "sh9.txt is not 9 lines of 'r g b'";
    EXPECT_NE(run.output.find("specular level 4/4"), std::string::npos) << "no progress line per specular level";
    EXPECT_NE(run.output.find("diffuse (sh9)"), std::string::npos);
}

TEST(CliBake, ConstantRadianceBakesToThatConstant) {
    // Mantissas near the top of RGBE's 8 bits, so that the file's own quantisation (at most 1/mantissa, here 0.41%)
    // stays inside the 0.5% bound; the expected value is the one the input file holds.
    const Rgb radiance{255.0 / 256.0, 250.0 / 256.0, 245.0 / 256.0};
    const std::string directory = freshDirectory("constant");
    const std::string input = directory + "/constant.hdr";
    writeHdr(input, 256, 128, [&](int, int) { return radiance; });
    ASSERT_EQ(worstRelativeError(readHdr(input), radiance), 0.0) << "the test's own .hdr writer is off";

    const std::string out = directory + "/maps";
    const ProgramRun run = runGlint("bake " + input + " -o " + out);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const HdrImage diffuse = readHdr(out + "/diffuse.hdr");
    ASSERT_EQ(diffuse.width, 64);
    const double diffuseError = worstRelativeError(diffuse, radiance);
    const double sh9Error = worstRelativeError(readHdr(out + "/diffuse-sh9.hdr"), radiance);
    const double seedError = worstRelativeError(readHdr(out + "/dcm-approx.hdr"), radiance);
    const double reflectionError = worstRelativeError(readHdr(out + "/reflection.hdr"), radiance);
    const HdrImage reflection = readHdr(out + "/reflection.hdr");
    EXPECT_EQ(reflection.width, 256);
    EXPECT_EQ(reflection.height, 128);
    std::printf(
        "constant radiance, worst relative error: diffuse %.4f%%, diffuse-sh9 %.4f%%, dcm-approx %.4f%%, "
        "reflection %.4f%% (bound 0.5%%)\n",
        100 * diffuseError, 100 * sh9Error, 100 * seedError, 100 * reflectionError);
    EXPECT_LT(diffuseError, 0.005);
    EXPECT_LT(sh9Error, 0.005);
    EXPECT_LT(seedError, 0.005);
    EXPECT_LT(reflectionError, 0.005);

    // L00 = integral of L Y00 dOmega = 0.282095 * 4 pi * L; every other coefficient integrates to zero.
    const std::vector<Rgb> sh9 = readSh9(out + "/sh9.txt");
    ASSERT_EQ(sh9.size(), 9u) << "sh9.txt is not 9 lines of 'r g b'";
    const double fourPi = 4.0 * 3.14159265358979323846;
    const Rgb expectedL00{0.282095 * fourPi * radiance.r, 0.282095 * fourPi * radiance.g,
                          0.282095 * fourPi * radiance.b};
    const double l00Error = std::max({std::abs(sh9[0].r - expectedL00.r) / expectedL00.r,
                                      std::abs(sh9[0].g - expectedL00.g) / expectedL00.g,
                                      std::abs(sh9[0].b - expectedL00.b) / expectedL00.b});
    double largestHigher = 0.0;
    for (std::size_t i = 1; i < 9; ++i) {
        largestHigher = std::max({largestHigher, std::abs(sh9[i].r), std::abs(sh9[i].g), std::abs(sh9[i].b)});
    }
    // Reached: L00 2.9e-8 (float rounding), the others 4.9e-5 of L00 (the texel-centre rule's error for the
    // quadratic band, Sh9.ConstantEnvironmentGivesPiTimesRadiance).
    std::printf(
        "L00 = %.6f %.6f %.6f, expected %.6f %.6f %.6f: relative error %.2g (bound 1e-7); largest other |L_lm| "
        "%.2e (bound 1.5e-4 * L00)\n",
        sh9[0].r, sh9[0].g, sh9[0].b, expectedL00.r, expectedL00.g, expectedL00.b, l00Error, largestHigher);
    EXPECT_LT(l00Error, 1e-7);
    EXPECT_LT(largestHigher, 1.5e-4 * expectedL00.r);
}

TEST(CliBake, DualHemisphereInputPutsTheFrontHalfAtPlusZ) {
    // Left half (front hemisphere, z > 0) bright, right half (back, z < 0) dark. In the equirect reflection map the
    // centre column is -z and the outer columns +z (CONVENTIONS.md).
    const std::string directory = freshDirectory("dual");
    const std::string input = directory + "/dual.hdr";
    const Rgb bright{0.75, 0.75, 0.75};
    const Rgb dark{0.125, 0.125, 0.125};
    writeHdr(input, 256, 128, [&](int x, int) { return x < 128 ? bright : dark; });
    const std::string out = directory + "/maps";
    const ProgramRun run = runGlint("bake " + input + " -o " + out + " --from dual-hemisphere --size 64x32");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const HdrImage reflection = readHdr(out + "/reflection.hdr");
    ASSERT_EQ(reflection.width, 64);
    const Rgb back = reflection.at(32, 16);  // -z
    const Rgb front = reflection.at(0, 16);  // +z (u = 0 wraps to phi = -pi)
    std::printf("reflection at -z %.4f (expected %.4f), at +z %.4f (expected %.4f)\n", back.r, dark.r, front.r,
                bright.r);
    EXPECT_NEAR(back.r, dark.r, 0.01);
    EXPECT_NEAR(front.r, bright.r, 0.01);

    // The same file read as an equirect image puts the bright half at u < 0.5 instead: -x, not +z.
    const std::string asEquirect = directory + "/as-equirect";
    ASSERT_EQ(runGlint("bake " + input + " -o " + asEquirect + " --size 64x32").exitCode, 0);
    EXPECT_NEAR(readHdr(asEquirect + "/reflection.hdr").at(16, 16).r, bright.r, 0.01);

    const std::string square = directory + "/square.hdr";
    writeHdr(square, 64, 64, [&](int, int) { return bright; });
    const ProgramRun notDual = runGlint("bake " + square + " -o " + out + " --from dual-hemisphere");
    std::printf("%s", notDual.output.c_str());
    EXPECT_EQ(notDual.exitCode, 1);
    EXPECT_NE(notDual.output.find(square), std::string::npos);

    // Only an image file holds a dual-hemisphere map; the others are named by their kind, not read as files.
    const ProgramRun studio = runGlint("bake default -o " + out + " --from dual-hemisphere");
    EXPECT_EQ(studio.exitCode, 1);
    EXPECT_NE(studio.output.find("glint bake: --from dual-hemisphere reads an image file, not the built-in source 'default'"),
              std::string::npos)
        << studio.output;
}

TEST(CliBake, BakesACameraSource) {
    const std::string out = freshDirectory("virtual") + "/maps";
    const ProgramRun run = runGlint("bake \"virtual:" + test::sourcePath("assets/probes/studio_small_03_256.hdr") +
                                    "?size=160x120&seed=7\" -o " + out + " --size 64x32 --levels 3");
    std::printf("%s", run.output.c_str());
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(readHdr(out + "/reflection.hdr").width, 64);
    EXPECT_EQ(readHdr(out + "/specular-2.hdr").width, 16);
    EXPECT_FALSE(fs::exists(out + "/specular-3.hdr"));
    EXPECT_EQ(readSh9(out + "/sh9.txt").size(), 9u);
}

TEST(CliBake, BadInputsAreNamedAndExitOne) {
    const std::string directory = freshDirectory("errors");
    const std::string out = directory + "/maps";
    const std::string missing = directory + "/no-such-probe.hdr";
    const std::string notADirectory = directory + "/a-file";
    std::ofstream(notADirectory) << "not a directory\n";
    struct Case {
        std::string arguments;
        std::string named;
    };
    const Case cases[] = {
        {"bake " + missing + " -o " + out, missing},
        {"bake default -o " + out + " --size 100x20", "--size"},
        {"bake default -o " + out + " --size 0x0", "--size"},
        {"bake default -o " + out + " --size wide", "--size"},
        {"bake default -o " + out + " --from cube", "--from"},
        {"bake default -o " + out + " --levels 40", "--levels"},
        {"bake default -o " + notADirectory + "/maps", notADirectory},
    };
    for (const Case& c : cases) {
        const ProgramRun run = runGlint(c.arguments);
        std::printf("%s", run.output.c_str());
        EXPECT_EQ(run.exitCode, 1) << c.arguments;
        EXPECT_NE(run.output.find(c.named), std::string::npos) << "the error does not name " << c.named;
    }
}

TEST(CliBake, UsageErrorsExitTwo) {
    EXPECT_EQ(runGlint("bake").exitCode, 2);
    EXPECT_EQ(runGlint("bake default").exitCode, 2);
    EXPECT_EQ(runGlint("bake default -o").exitCode, 2);
    const ProgramRun unknown = runGlint("bake default -o x --colour red");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.output.find("unknown option '--colour'"), std::string::npos);
}

}  // namespace
}  // namespace glint
