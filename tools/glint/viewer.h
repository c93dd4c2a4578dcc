#pragma once
// The live viewer behind `glint view`: renders a UI in a window, reloads it when a file it was built from changes
// (Ui::sourceFiles: the markup, its includes, pictures, models, material maps, the lighting's image), keeping the
// last good UI and showing the diagnostics over it, turns the device with a right-drag or the arrow keys, feeds
// pointer and keyboard input to the UI, shows frame statistics and takes screenshots.
#include <glint/Lighting.h>
#include <glint/Orientation.h>
#include <glint/Result.h>
#include <glint/Ui.h>
#include <glint/WindowBackend.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace glint::cli {

struct ViewerOptions {
    std::string uiPath;
    std::string screenshotPrefix = "glint-screenshot";
    // Called every frame with the seconds since start; returns the orientation to use, or nothing to keep the one
    // the mouse and keys set (an orientation source, when the user gave one).
    std::function<std::optional<Orientation>(double seconds)> orientationSource;
    int maxFrames = 0;  // 0 runs until the window closes; tests stop after a number of frames
    // Builds the lighting a UI declares (with the command line's overrides): again when a reload changes what
    // builds it, or the image it was built from changed.
    std::function<Result<std::unique_ptr<Lighting>>(const LightingDeclaration&)> buildLighting;
};

// `lighting` is what options.buildLighting built for the UI as loaded.
int runViewer(Ui& ui, std::unique_ptr<Lighting> lighting, WindowBackend& window, const ViewerOptions& options);

}  // namespace glint::cli
