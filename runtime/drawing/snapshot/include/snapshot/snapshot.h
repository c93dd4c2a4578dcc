#pragma once
// One headless frame of a UI file: what `glint snap` writes and what the snapshot tests compare.
#include <glint/Diagnostic.h>
#include <glint/Image.h>
#include <glint/Lighting.h>
#include <glint/Orientation.h>
#include <glint/RenderBackend.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct SnapshotRequest {
    std::string uiPath;
    std::optional<PixelSize> size;          // in UI units; default: the size the <ui> element declares
    // The device pixel ratio the frame is drawn for: the image is size x scale pixels, and a UI under the default
    // scale policy lays out at `size` and draws each UI unit this many pixels large.
    float scale = 1.0f;
    std::optional<std::string> environment; // default: the <lighting source> of the UI
    YawPitchRollDegrees orientation;
    // Which <import plugin> elements may load (glint/Plugin.h) and the plugins given with --plugin.
    PluginImports plugins;
    // Declared data set before the actions, in order: "PATH=VALUE", the value read as the path's declared type.
    // The imported plugins' sample data comes first, for each path the UI declares.
    std::vector<std::string> data;
    // What a user did before the frame, in order: "hover:ID", "press:ID" (held down), "focus:ID" (by Tab),
    // "set:ID.PROPERTY=VALUE", "scroll:ID=DX,DY" (a wheel at the centre of scroll view ID moving its content by
    // DX, DY pixels: scroll:tracks=0,-240 scrolls it up by 240) or "drag:ID=DX,DY,SECONDS" (a pointer pressed at
    // the centre of ID, moved by DX, DY over SECONDS in frames of 1/60 s, and let go: a flick), "type:ID=TEXT"
    // (text field ID focused, as Tab would, and TEXT typed at its caret) or "key:ID=NAME" (ID focused and the key
    // NAME pressed: Left, Home, Backspace, Enter, Shift+Left, Control+A; include/glint/Input.h).
    std::vector<std::string> actions;
    // How long after the data and the actions the frame is drawn, in seconds; none runs every transition and
    // flick to its end.
    std::optional<double> time;
    // Draw the lighting maps over the frame's bottom-left corner and name them at its top-left, as the
    // viewer's inspector does.
    bool inspector = false;
};

struct SnapshotResult {
    Rgba8Image image;                     // empty when the frame could not be made
    std::vector<Diagnostic> diagnostics;  // from the markup, then what overflows its container in the frame
    std::string error;                    // a failure outside the markup (environment, GL), or empty
    std::string backend;                  // the backend description, for reports
    std::vector<std::string> inspectorLines;  // what the inspector wrote over the frame, when asked for
    bool ok() const { return !image.empty(); }
};

SnapshotResult renderSnapshot(const SnapshotRequest& request);

// A request made ready to draw, as many frames as wanted: the UI loaded, laid out and acted on, its lighting,
// a headless backend and a renderer. `glint snap` draws it once, `glint bench` many times.
struct HeadlessScene {
    std::unique_ptr<Ui> ui;
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<RenderBackend> backend;
    std::unique_ptr<Renderer> renderer;
    std::vector<Diagnostic> diagnostics;  // from the markup, then what overflows its container in the frame
    std::string error;                    // what stopped it outside the markup, or empty
    bool ready() const { return renderer != nullptr; }
};

HeadlessScene openHeadlessScene(const SnapshotRequest& request);

// The inspector's lines of text (glint view's `i`, glint snap --inspector): the maps the UI is lit with, and the
// frame budget's step for glass.
std::vector<std::string> inspectorLines(const Ui& ui, const EnvironmentMaps& maps);

// What the plugins a UI imports bring to a preview besides their types: the sample data of each path `ui` declares,
// then the handlers. A plugin given with --plugin that the UI does not import brings its types only, so that one
// given to a whole cases file sets no other UI's data. glint snap, bench, test and view call it once after loading;
// the viewer's reload keeps the data.
Result<bool> applyPluginPreviews(Ui& ui);

}  // namespace glint
