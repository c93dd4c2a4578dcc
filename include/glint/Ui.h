#pragma once
// A loaded UI: the widget tree built from a markup file, and what its <lighting> element asks for.
#include <glint/Diagnostic.h>
#include <glint/EnvironmentMaps.h>
#include <glint/Input.h>
#include <glint/Result.h>
#include <glint/RenderBackend.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

enum class ToneMapOperator {
    Highlight,  // identity up to a knee, then a smooth shoulder: authored UI colours stay exact
    Aces,       // the ACES filmic fit (Narkowicz 2015)
    Reinhard,   // x / (1 + x)
    Clamp,      // no tone mapping
};

// The <lighting> element: the shared environment and how its HDR result reaches the display.
struct LightingDeclaration {
    std::string source = "default";
    int reflectionWidth = 256;
    int specularLevels = 5;
    DiffuseMethod diffuseMethod = DiffuseMethod::Convolution;
    ToneMapOperator toneMap = ToneMapOperator::Highlight;
    float exposureEv = 0.0f;
};

enum class OutputFormat {
    Rgb888,  // 8 bits per channel
    Rgb565,  // the seed's 16-bit mobile format: 5 bits red and blue, 6 green
};

// How the HDR frame reaches the display: attributes of <ui>.
struct DisplayDeclaration {
    OutputFormat output = OutputFormat::Rgb888;
    bool dither = true;           // triangular dither before quantising
    float bloom = 0.05f;          // strength of the glow around radiance above 1.0; 0 turns bloom off
    bool legibilityGuard = true;  // back labels whose contrast with what is behind them is under 4.5:1
};

struct UiTree;  // the widget tree; defined in widgets/, used by the renderer

class Ui;
struct UiLoadResult {
    std::unique_ptr<Ui> ui;               // null when any diagnostic is an error
    std::vector<Diagnostic> diagnostics;  // errors and warnings, in source order
};

class Ui {
public:
    static UiLoadResult loadFile(const std::string& path);
    // `fileName` names the text in diagnostics and resolves relative paths.
    static UiLoadResult loadString(std::string_view markup, const std::string& fileName);

    // Reads the UI's file again, for live editing. When it compiles, the new tree replaces the old one and takes
    // over the data model (values and observers) and the registered handlers; when it does not, the current tree
    // keeps running. Returns the new file's diagnostics either way. Invalidates references into tree().
    std::vector<Diagnostic> reload();

    // Advances transitions by `seconds` of the frame clock.
    void update(double seconds);

    // Sets a widget's property by name from its markup text ("0.5", "#ff0000", "gold"), as an attribute would;
    // the error names the unknown id, the unknown property or what the value should have been.
    Result<bool> setProperty(const std::string& id, const std::string& property, const std::string& value);
    // A property's current value as markup text, or an error naming the unknown id or property.
    Result<std::string> property(const std::string& id, const std::string& property) const;

    // Places the widgets in a framebuffer of `size`; the renderer does this every frame, input uses the result.
    void layout(PixelSize size);
    // Feeds input; true when it changed something (a state, a value, the focus) or called a handler.
    bool handlePointer(const PointerEvent& event);
    bool handleKey(NavigationKey key);
    // The id of the topmost interactive widget under (x, y), or empty.
    std::string hitTest(float x, float y) const;
    // The id of the focused widget, or empty.
    std::string focusedId() const;

    // The size the root element declares (<ui width height>).
    PixelSize declaredSize() const;
    const LightingDeclaration& lighting() const;
    const DisplayDeclaration& display() const;

    explicit Ui(std::unique_ptr<UiTree> tree);
    ~Ui();
    Ui(const Ui&) = delete;
    Ui& operator=(const Ui&) = delete;

    UiTree& tree() { return *tree_; }
    const UiTree& tree() const { return *tree_; }

private:
    std::unique_ptr<UiTree> tree_;
};

}  // namespace glint
