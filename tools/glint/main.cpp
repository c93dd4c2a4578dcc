// glint: render, check and inspect Glint UIs from the command line.
#include <glint/Version.h>

#include "capture_commands.h"
#include "commands.h"
#include "text/asset_directory.h"

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: glint COMMAND [ARGS]\n"
    "\n"
    "commands (glint COMMAND --help prints the command's options):\n"
    "  snap UI.xml -o OUT.png      render one frame headless and write an 8-bit sRGB PNG\n"
    "  bench UI.xml                render frames headless and print their times\n"
    "  test CASES                  render a cases file's snapshot cases and compare them with their goldens\n"
    "  view UI.xml                 open the UI in a window, rendered live\n"
    "  record SOURCE -o DIR        record camera frames (frames:DIR) from a camera source\n"
    "  calibrate SOURCE -o camera.yml\n"
    "                              recover a camera response curve from an exposure bracket\n"
    "  bake SOURCE -o DIR          write the baked lighting maps (.hdr) and sh9.txt into DIR\n"
    "  lint UI.xml...              check UI files and print their diagnostics\n"
    "  fmt UI.xml...               print UI files in canonical form, rewrite them, or check that they are\n"
    "  schema                      print the markup's XML Schema\n"
    "  version                     print the version and the asset folder in use\n"
    "\n"
    "SOURCE is 'default' (the built-in studio) or an equirect image (.hdr, .exr, .png, .jpg).\n"
    "Orientation angles are degrees, R = Ry(yaw) Rx(pitch) Rz(roll).\n"
    "An orientation source SPEC is fixed:YAW,PITCH,ROLL, script:FILE or iio[:DEVICE_DIR].\n"
    "snap, bench, test, view, lint and fmt take --plugin PATH, --no-plugins and --plugin-dir-allow DIR:\n"
    "markup that imports a plugin loads native code (docs/embedding.md).\n";

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    const std::string_view command = argv[1];
    const std::vector<std::string> arguments(argv + 2, argv + argc);
    if (command == "snap") return glint::cli::snapCommand(arguments);
    if (command == "lint") return glint::cli::lintCommand(arguments);
    if (command == "fmt") return glint::cli::fmtCommand(arguments);
    if (command == "schema") return glint::cli::schemaCommand(arguments);
    if (command == "view") return glint::cli::viewCommand(arguments);
    if (command == "bake") return glint::cli::bakeCommand(arguments);
    if (command == "bench") return glint::cli::benchCommand(arguments);
    if (command == "test") return glint::cli::testCommand(arguments);
    if (command == "record") return glint::cli::recordCommand(arguments);
    if (command == "calibrate") return glint::cli::calibrateCommand(arguments);
    if (command == "version" || command == "--version") {
        const std::string& assets = glint::assetDirectory().path;
        std::printf("glint %s\nassets: %s\n", GLINT_VERSION_STRING, assets.empty() ? "none found" : assets.c_str());
        return 0;
    }
    if (command == "help" || command == "--help" || command == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    std::fprintf(stderr, "glint: unknown command '%s'\n\n%s", std::string(command).c_str(), kUsage);
    return 2;
}
