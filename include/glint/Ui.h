#pragma once
// A loaded UI: the widget tree built from a markup file, and what its <lighting> element asks for.
#include <glint/Clipboard.h>
#include <glint/DataValue.h>
#include <glint/Diagnostic.h>
#include <glint/EnvironmentMaps.h>
#include <glint/Export.h>
#include <glint/Input.h>
#include <glint/ListModel.h>
#include <glint/Plugin.h>
#include <glint/RenderBackend.h>
#include <glint/Result.h>
#include <glint/WidgetType.h>

#include <glm/vec4.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace glint {

enum class ToneMapOperator {
    Highlight,  // identity up to a knee, then a smooth shoulder: authored UI colours stay exact
    Aces,       // the ACES filmic fit (Narkowicz 2015)
    Reinhard,   // x / (1 + x)
    Clamp,      // no tone mapping
};

// Whole numbers from `minimum` to `maximum`, both included.
struct IntRange {
    int minimum = 0;
    int maximum = 0;
    constexpr bool contains(int value) const { return value >= minimum && value <= maximum; }
};

// The <lighting> element: the shared environment and how its HDR result reaches the display.
struct LightingDeclaration {
    // What reflection-size and specular-levels take: the markup and Lighting::Builder check these same bounds.
    static constexpr IntRange kReflectionWidths{16, 2048};
    static constexpr IntRange kSpecularLevels{2, 8};

    std::string source = "default";
    int reflectionWidth = 256;
    int specularLevels = 5;
    DiffuseMethod diffuseMethod = DiffuseMethod::Convolution;
    ToneMapOperator toneMap = ToneMapOperator::Highlight;
    float exposureEv = 0.0f;
    bool operator==(const LightingDeclaration&) const = default;
};

enum class OutputFormat {
    Rgb888,  // 8 bits per channel
    Rgb565,  // the levels of the seed's 16-bit mobile format (5 bits red and blue, 6 green), in an 8-bit target
};

// The ladder glass steps down when frames run over <ui frame-budget> (Ui::recordFrameTime), each step keeping
// the ones before it: the cheapest loss of look first.
enum class GlassStep {
    Full,                 // every glass as its material says
    NoDispersion,         // lensing rims bend all colours alike: one read of the backdrop instead of three
    LowerBlurResolution,  // the blur behind glass at half the resolution it would take (a quarter of the texels)
    OpaquePlates,         // every glass an opaque lit plate, as reduce-transparency draws it: no capture, no blur
};

// How the HDR frame reaches the display: attributes of <ui>.
struct DisplayDeclaration {
    OutputFormat output = OutputFormat::Rgb888;
    bool dither = true;           // triangular dither before quantising
    float bloom = 0.05f;          // strength of the glow around radiance above 1.0; 0 turns bloom off
    bool legibilityGuard = true;  // back labels whose contrast with what is behind them is under 4.5:1
    // Every glass drawn as an opaque lit plate, as a system's accessibility setting asks (Ui::setReduceTransparency).
    bool reduceTransparency = false;
    // Frames measured longer than this step glass down the GlassStep ladder (Ui::recordFrameTime); 0: never.
    double frameBudgetSeconds = 0.0;
    bool operator==(const DisplayDeclaration&) const = default;
};

// How a UI fills a framebuffer of another size than it declares (<ui scale>). Layout works in UI units; the frame is
// drawn in framebuffer pixels, so text and shapes are as sharp at any scale as at 1.
enum class ScalePolicy {
    Device,  // a UI unit is the device's pixel ratio in pixels (1 headless; a HiDPI window's 2): the layout reflows
    Fit,     // the declared size, scaled to fill the framebuffer keeping its aspect and centred in it
    None,    // a UI unit is a framebuffer pixel whatever the device's ratio: the layout reflows
};

// Where the last layout put UI units in the framebuffer: pixel = unit * scale + offset. Pointer events arrive in
// framebuffer pixels and go back through it, so a press at 2x reaches the widget drawn there.
struct UiTransform {
    float scale = 1.0f;  // framebuffer pixels per UI unit
    float offsetX = 0.0f;
    float offsetY = 0.0f;
    bool operator==(const UiTransform&) const = default;
};

// What a registered handler hears: the event ("click", "change") and the id of the widget whose on-click or
// on-change attribute named the handler (empty when that widget has no id).
struct UiEvent {
    std::string name;
    std::string widgetId;
};

// A point in a widget's frame as fractions of its width and height from its top-left corner: {0.5, 0.5} is its
// centre, {1.2, 0.5} lies beyond its right edge.
struct FramePoint {
    float x = 0.5f;
    float y = 0.5f;
};

struct UiTree;       // the widget tree behind a Ui: the toolkit's own, not API
struct UiInternals;  // the toolkit's reach into a Ui (the renderer, the tests): not API either

class Ui;
struct UiLoadResult {
    std::unique_ptr<Ui> ui;               // null when any diagnostic is an error
    std::vector<Diagnostic> diagnostics;  // errors and warnings, in source order
};

class GLINT_API Ui {
public:
    // `widgetTypes` are the custom elements the markup may use (include/glint/WidgetType.h); `plugins` says which
    // <import plugin> elements may load their library (include/glint/Plugin.h). reload() keeps both.
    static UiLoadResult loadFile(const std::string& path, const WidgetRegistry& widgetTypes = {},
                                 const PluginImports& plugins = {});
    // `fileName` names the text in diagnostics and resolves relative paths.
    static UiLoadResult loadString(std::string_view markup, const std::string& fileName,
                                   const WidgetRegistry& widgetTypes = {}, const PluginImports& plugins = {});

    // Reads the UI's file again, for live editing. When it compiles, the new tree replaces the old one and takes
    // over the data model (values and observers) and the registered handlers; when it does not, the current tree
    // keeps running. Returns the new file's diagnostics either way.
    std::vector<Diagnostic> reload();
    // Every file the UI was built from, each once: the markup file, the files it includes, the pictures and
    // models its widgets show, its materials' maps and the lighting's image. A reload that failed adds the files
    // it looked for (an include that was missing, say), so that watching these for changes and calling reload()
    // on one follows every edit a user makes.
    const std::vector<std::string>& sourceFiles() const;

    // The plugins the markup imported, in the order of their imports: what previews take sample data and handlers
    // from.
    const std::vector<Plugin>& plugins() const;

    // Advances transitions by `seconds` of the frame clock.
    void update(double seconds);

    // Sets a widget's property by name from its markup text ("0.5", "#ff0000", "gold"), as an attribute would;
    // the error names the unknown id, the unknown property or what the value should have been.
    Result<bool> setProperty(const std::string& id, const std::string& property, const std::string& value);
    // A property's current value as markup text, or an error naming the unknown id or property.
    Result<std::string> property(const std::string& id, const std::string& property) const;

    // The data model, by dotted path as <value name="..."> in <data> declares it. The model and its observers outlive
    // reload(). setData fails, changing nothing, for an undeclared path or a value of another type than the
    // declaration's; setting the value a path already holds notifies nobody.
    using ObserverId = std::uint64_t;
    // The model keeps a number as given; a widget bound to it shows it held in the widget's range (a slider
    // from 5 to 30 set to 99 shows 30, and the model keeps 99 until the user moves the slider).
    Result<bool> setData(const std::string& path, UiDataValue value);
    // Any integer or floating-point type sets a number: setData("thermo.target", 19). (Without this, an int
    // would not choose between the variant's double and bool.)
    template <typename Number>
        requires(std::is_arithmetic_v<Number> && !std::is_same_v<Number, bool> && !std::is_same_v<Number, char>)
    Result<bool> setData(const std::string& path, Number value) {
        return setData(path, UiDataValue(static_cast<double>(value)));
    }
    Result<UiDataValue> data(const std::string& path) const;
    // `observer` hears every later change of `path`, from setData, a binding or input. The path need not be
    // declared yet (a reload may declare it). Unobserve before anything the observer captures dies. An empty
    // observer observes nothing and gets id 0, which unobserveData ignores.
    ObserverId observeData(const std::string& path, std::function<void(const UiDataValue&)> observer);
    void unobserveData(ObserverId id);
    // The list <list name="..."> in <data> declares (include/glint/ListModel.h); the error names an undeclared
    // path, with the nearest list's, or a path that is a value, not a list.
    Result<ListModel> list(const std::string& path);

    // The function markup names in on-click="NAME" or on-change="NAME"; replaces one registered under `name`.
    // Handlers outlive reload(). A handler may set data or properties; it runs inside handlePointer/handleKey.
    // An empty function unregisters `name`.
    void registerHandler(const std::string& name, std::function<void(const UiEvent&)> handler);
    // False when no handler is registered under `name`.
    bool unregisterHandler(const std::string& name);

    // Places the widgets in a framebuffer of `size` pixels on a device with `devicePixelRatio` pixels per point, as
    // the UI's scale policy says; the renderer does this every frame (with its backend's ratio), input uses the
    // result. Until the first layout, input, hitTest and frameOf lay the UI out at its declared size themselves;
    // reload() lays the new tree out at the last size and ratio.
    void layout(PixelSize size, float devicePixelRatio = 1.0f);
    // The mapping of UI units to framebuffer pixels the last layout chose (identity before one).
    UiTransform transform() const;
    // Feeds input; true when it changed something (a state, a value, the focus) or called a handler.
    bool handlePointer(const PointerEvent& event);
    bool handleKey(NavigationKey key);
    // A named key with its modifiers (Input.h): the focused text field edits with it (arrows, Home, End, Backspace,
    // Delete, Enter, Control+A, C, X, V); otherwise it navigates as the NavigationKey it stands for (Tab, Shift+Tab,
    // Enter and Space activate, the arrows, Page Up and Down, Home and End). False when it did nothing.
    bool handleKey(const KeyEvent& event);
    // Text as typed, UTF-8 (one character or an input method's whole commit): the focused text field inserts it at
    // its caret. Apart from handleKey, so that a key's text comes from the keyboard layout and the input method,
    // not from the key's name. False when no editable text field has the focus or nothing was inserted.
    bool handleText(std::string_view utf8);
    // Whether the focused widget takes text (an editable text field): a window should then send it text rather
    // than read letter keys as its own shortcuts, as Dear ImGui's WantTextInput says.
    bool wantsText() const;
    // Where text fields cut and copy to and paste from; the Ui's own in-memory clipboard until given one, and again
    // when given null. A window backend offers the system's (WindowBackend::clipboard). reload() keeps it.
    void setClipboard(std::shared_ptr<Clipboard> clipboard);
    // The wheel or trackpad: moves the content of the innermost scroll view under the pointer that scrolls along
    // the delta; true when it moved.
    bool handleWheel(const WheelEvent& event);
    // The id of the topmost interactive widget under (x, y) in framebuffer pixels, or empty.
    std::string hitTest(float x, float y) const;
    // The rectangle widget `id` was last laid out in, in UI pixels; the error names an unknown id and the UI's
    // nearest one.
    Result<UiRect> frameOf(const std::string& id) const;

    // Input for tests and automation, sent through handlePointer as a user's pointer would give it, at the last
    // layout: hover moves the pointer to the centre of `id`; press moves it there and holds it down (a later
    // Release event lets go); click presses and releases there; drag presses at `from` in the widget's frame,
    // moves to `to` and releases there. Each sends nothing and fails, naming the widget, for an unknown id or when
    // a pointer at that point would reach another widget or none (the widget is hidden, disabled, covered or takes
    // no input); otherwise it returns what handlePointer did (true: something changed or a handler ran).
    Result<bool> hover(const std::string& id);
    Result<bool> press(const std::string& id);
    Result<bool> click(const std::string& id);
    Result<bool> drag(const std::string& id, FramePoint from, FramePoint to);
    // Scrolls the scroll view `id` as a wheel at its centre would, by (dx, dy) pixels of content motion
    // (WheelEvent: dy < 0 scrolls the content up). Fails, naming the widget, for an unknown id, a widget that is
    // no scroll view, or when a wheel there would reach another scroll view or none.
    Result<bool> scroll(const std::string& id, float dx, float dy);
    // Types `utf8` into the text field `id` as a user would: the field takes the focus first as Tab gives it (the
    // caret at the end of what it holds) unless it has it already, then the text arrives through handleText. Fails,
    // naming the widget, for an unknown id, a widget that is no text field, or one that takes no focus.
    Result<bool> type(const std::string& id, std::string_view utf8);
    // Presses `key` with widget `id` focused, giving the focus first as Tab would (when it is not the focused
    // widget already), then sends the key through handleKey. Fails, naming the widget, for an unknown id or one
    // that takes no focus.
    Result<bool> pressKey(const std::string& id, const KeyEvent& key);
    // The id of the focused widget, or empty.
    std::string focusedId() const;

    // The size the root element declares (<ui width height>), in UI units.
    PixelSize declaredSize() const;
    ScalePolicy scalePolicy() const;
    const LightingDeclaration& lighting() const;
    const DisplayDeclaration& display() const;
    // Turns every glass into an opaque lit plate from the next frame on, overriding <ui reduce-transparency>: an
    // application passes on the system's accessibility setting.
    void setReduceTransparency(bool reduce);
    // The frame budget in seconds, overriding <ui frame-budget>; 0 turns it off and draws glass in full again.
    void setFrameBudget(double seconds);
    // How long the last frame drawn took, as the application measured it (from the start of its work to the
    // present). Over the budget kFramesOverBudget (3) times in a row, glass steps down the GlassStep ladder;
    // under 80% of it kFramesUnderBudget (60) times in a row, it steps back up; a frame between leaves the step
    // (widgets/frame_budget.h). Without a budget it does nothing.
    void recordFrameTime(double seconds);
    // The step glass is drawn at from the next frame on.
    GlassStep glassStep() const;

    ~Ui();
    Ui(const Ui&) = delete;
    Ui& operator=(const Ui&) = delete;

private:
    friend struct UiInternals;
    explicit Ui(std::unique_ptr<UiTree> tree);  // loadFile and loadString make a Ui
    std::unique_ptr<UiTree> tree_;
};

}  // namespace glint
