// glint bake SOURCE -o DIR [--size WxH] [--from equirect|dual-hemisphere] [--levels N]: writes the maps that
// Lighting bakes from one environment as Radiance .hdr files plus the SH9 coefficients as text (docs/lighting.md,
// "Baking to files"). The maps go through bakeEnvironment, the same code the runtime uses, so the files show
// exactly what a widget is lit with.
#include "command_line.h"
#include "commands.h"

#include "camera/dual_hemisphere.h"
#include "lighting/diffuse_map.h"
#include "lighting/environment_baker.h"
#include "lighting/environment_image.h"
#include "scene/environment_source.h"
#include "scene/live_environment.h"
#include "source/source_spec.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace glint::cli {
namespace {

const CommandSyntax kBake{
    .name = "bake",
    .usage = "usage: glint bake SOURCE -o DIR [options]\n"
             "  write the baked lighting maps (.hdr) and sh9.txt into DIR\n"
             "  --size WxH                       the reflection map, 2:1, 16x8..4096x2048\n"
             "  --from equirect|dual-hemisphere  the layout of an image SOURCE (default equirect)\n"
             "  --levels N                       the specular chain's levels, 2..8\n",
    .valued = {"-o", "--output", "--size", "--from", "--levels"},
    .positionals = {"SOURCE"},
};

// The diffuse maps are small: the cosine kernel leaves nothing finer to see (docs/lighting.md).
constexpr int kDiffuseWidth = 64;

enum class InputLayout { Equirect, DualHemisphere };

void progress(const std::string& line) { std::fprintf(stderr, "glint bake: %s\n", line.c_str()); }

std::string sizeText(const RadianceImage& image) {
    return std::to_string(image.width()) + "x" + std::to_string(image.height());
}

// The environment in the equirect layout. A dual-hemisphere image is resampled with the renderer's own lookup
// (seed eq. 4.2 band blend) at the width of the dual map, which keeps its texel count.
Result<RadianceImage> readInput(const std::string& sourceSpec, InputLayout layout) {
    if (layout == InputLayout::Equirect) return readEnvironment(sourceSpec);
    // Only an image file holds a dual-hemisphere map: every other source delivers the equirect layout.
    Result<SourceSpec> spec = parseSourceSpec(sourceSpec);
    if (!spec) return spec.failure();
    if (spec.value().kind != SourceKind::Image) {
        return Error{"--from dual-hemisphere reads an image file, not the " + std::string(sourceKindName(spec.value().kind)) +
                     " source '" + sourceSpec + "'"};
    }
    Result<RadianceImage> dualMap = loadEnvironmentImage(sourceSpec);
    if (!dualMap) return dualMap.failure();
    const RadianceImage& dual = dualMap.value();
    if (dual.width() != 2 * dual.height()) {
        return Error{"dual-hemisphere image '" + sourceSpec + "' is " + sizeText(dual) +
                     "; the layout is 2H x H (CONVENTIONS.md)"};
    }
    RadianceImage equirectMap(dual.width(), dual.width() / 2);
    dual::toEquirect(dual.view(), equirectMap.view());
    return equirectMap;
}

Result<void> writeMap(const std::filesystem::path& directory, const std::string& name, const RadianceImage& image) {
    const std::string path = (directory / name).string();
    progress("writing " + path + " (" + sizeText(image) + ")");
    return writeRadianceHdr(path, image.view());
}

Result<void> writeSh9(const std::filesystem::path& directory, const SphericalHarmonics9& sh9) {
    const std::string path = (directory / "sh9.txt").string();
    progress("writing " + path);
    std::ofstream file(path);
    char line[128];
    for (const glm::vec3& coefficient : sh9.coefficients) {
        std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", static_cast<double>(coefficient.r),
                      static_cast<double>(coefficient.g), static_cast<double>(coefficient.b));
        file << line;
    }
    file.close();
    if (!file) return Error{"cannot write '" + path + "'"};
    return {};
}

int fail(const std::string& message) {
    std::fprintf(stderr, "glint bake: %s\n", message.c_str());
    return 1;
}

}  // namespace

int bakeCommand(const std::vector<std::string>& arguments) {
    const CommandLine line = readCommandLine(kBake, arguments);
    if (!line.arguments) return line.exitStatus;
    const ParsedArguments& args = *line.arguments;
    const std::optional<std::string> output = args.option("-o") ? args.option("-o") : args.option("--output");
    if (!output) return usageMistake(kBake, "missing option -o DIR");
    const std::string sourceSpec = args.positionals.front();

    // Parameter values that parse but cannot be baked are errors of that parameter (exit 1), named in the message.
    BakeSettings settings;
    settings.diffuseWidth = kDiffuseWidth;
    settings.diffuseMethod = DiffuseMethod::Convolution;
    if (const auto text = args.option("--size")) {
        Result<PixelSize> size = parseSize(*text);
        if (!size) return fail(size.error());
        const PixelSize pixels = size.value();
        if (pixels.width != 2 * pixels.height || pixels.width < 16 || pixels.width > 4096) {
            return fail("--size '" + *text + "' must be 2:1 (equirect), 16x8..4096x2048");
        }
        settings.reflectionWidth = pixels.width;
    }
    if (const auto text = args.option("--levels")) {
        const Result<int> levels = parseCount("--levels", *text, 2, 8);
        if (!levels) return fail(levels.error());
        settings.specularLevels = levels.value();
    }
    InputLayout layout = InputLayout::Equirect;
    if (const auto text = args.option("--from")) {
        if (*text == "dual-hemisphere") {
            layout = InputLayout::DualHemisphere;
        } else if (*text != "equirect") {
            return fail("--from '" + *text + "' is not 'equirect' or 'dual-hemisphere'");
        }
    }

    const std::filesystem::path directory(*output);
    std::error_code status;
    std::filesystem::create_directories(directory, status);
    if (status || !std::filesystem::is_directory(directory)) {
        return fail("cannot create output directory '" + directory.string() + "'" +
                    (status ? ": " + status.message() : std::string()));
    }

    progress("reading " + sourceSpec + (layout == InputLayout::DualHemisphere ? " (dual-hemisphere)" : ""));
    Result<RadianceImage> input = readInput(sourceSpec, layout);
    if (!input) return fail(input.error());
    if (const std::optional<std::string> invalid = findInvalidRadiance(input.value().view())) {
        return fail("environment '" + sourceSpec + "': " + *invalid);
    }

    // One bake with the accurate diffuse method gives the specular chain, SH9 and diffuse.hdr; the two comparison
    // diffuse maps are made by the stages bakeEnvironment calls for those methods, from the same inputs it uses.
    progress("baking reflection " + std::to_string(settings.reflectionWidth) + "x" +
             std::to_string(settings.reflectionWidth / 2) + ", specular chain of " +
             std::to_string(settings.specularLevels) + " levels, SH9 and diffuse (convolution)...");
    const EnvironmentMaps maps = bakeEnvironment(input.value().view(), settings, Orientation{});
    progress("baking diffuse (sh9)...");
    RadianceImage diffuseSh9(kDiffuseWidth, kDiffuseWidth / 2);
    diffuseFromSh9(maps.sh9, diffuseSh9.view());
    progress("baking diffuse (seed 8x8 approximation)...");
    RadianceImage diffuseSeed(kDiffuseWidth, kDiffuseWidth / 2);
    seedApproxDiffuse(maps.reflection().view(), diffuseSeed.view());

    for (const auto& [name, image] :
         {std::pair<std::string, const RadianceImage*>{"reflection.hdr", &maps.reflection()},
          {"diffuse.hdr", &maps.diffuse},
          {"diffuse-sh9.hdr", &diffuseSh9},
          {"dcm-approx.hdr", &diffuseSeed}}) {
        if (Result<void> written = writeMap(directory, name, *image); !written) return fail(written.error());
    }
    const int lastLevel = static_cast<int>(maps.specular.size()) - 1;
    for (int level = 0; level <= lastLevel; ++level) {
        char roughness[32];
        std::snprintf(roughness, sizeof roughness, "%.2f",
                      lastLevel > 0 ? static_cast<double>(level) / lastLevel : 0.0);
        progress("writing specular level " + std::to_string(level) + "/" + std::to_string(lastLevel) + " (roughness " +
                 roughness + ")...");
        const std::string name = "specular-" + std::to_string(level) + ".hdr";
        if (Result<void> written = writeMap(directory, name, maps.specular[static_cast<std::size_t>(level)]);
            !written) {
            return fail(written.error());
        }
    }
    if (Result<void> written = writeSh9(directory, maps.sh9); !written) return fail(written.error());
    std::printf("baked %s into %s (%d specular levels)\n", sourceSpec.c_str(), directory.string().c_str(),
                lastLevel + 1);
    return 0;
}

}  // namespace glint::cli
