#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>
#include <glint/WindowBackend.h>

#include "command_line.h"
#include "commands.h"

#include <cstdio>

namespace glint::cli {

int viewCommand(const std::vector<std::string>& arguments) {
    Result<ParsedArguments> parsed = parseArguments(arguments, {"--env", "--size"});
    if (!parsed || parsed.value().positionals.size() != 1) {
        if (!parsed) std::fprintf(stderr, "glint view: %s\n", parsed.error().c_str());
        std::fputs("usage: glint view UI.xml [--env SOURCE] [--size WxH]\n", stderr);
        return 2;
    }
    const ParsedArguments& args = parsed.value();
    UiLoadResult loaded = Ui::loadFile(args.positionals.front());
    for (const Diagnostic& diagnostic : loaded.diagnostics) std::fputs(formatDiagnostic(diagnostic).c_str(), stderr);
    if (!loaded.ui) return 1;
    Ui& ui = *loaded.ui;

    PixelSize size = ui.declaredSize();
    if (const auto sizeText = args.option("--size")) {
        Result<PixelSize> parsedSize = parseSize(*sizeText);
        if (!parsedSize) {
            std::fprintf(stderr, "glint view: %s\n", parsedSize.error().c_str());
            return 2;
        }
        size = parsedSize.value();
    }
    const LightingDeclaration& declared = ui.lighting();
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder()
                                                     .source(args.option("--env").value_or(declared.source))
                                                     .reflectionWidth(declared.reflectionWidth)
                                                     .specularLevels(declared.specularLevels)
                                                     .diffuseMethod(declared.diffuseMethod)
                                                     .build();
    if (!lighting) {
        std::fprintf(stderr, "glint view: %s\n", lighting.error().c_str());
        return 1;
    }
    Result<std::unique_ptr<WindowBackend>> window = createWindowBackend(size, "Glint - " + args.positionals.front());
    if (!window) {
        std::fprintf(stderr, "glint view: %s\n", window.error().c_str());
        return 1;
    }
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*window.value());
    if (!renderer) {
        std::fprintf(stderr, "glint view: %s\n", renderer.error().c_str());
        return 1;
    }
    while (window.value()->pollEvents()) {
        if (Result<bool> drawn = renderer.value()->render(ui, *lighting.value()); !drawn) {
            std::fprintf(stderr, "glint view: %s\n", drawn.error().c_str());
            return 1;
        }
        window.value()->present();
    }
    return 0;
}

}  // namespace glint::cli
