#include "snapshot/snapshot.h"

#include "plugins/plugin_search.h"

#include "lighting/map_preview.h"
#include "markup/ui_internals.h"
#include "widgets/data_model.h"
#include "widgets/frame_budget.h"
#include "widgets/overflow.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace glint {

namespace {

// Numbers separated by commas, each whole: "0,-240" or "0,-300,0.12".
std::optional<std::vector<float>> parseNumbers(const std::string& text) {
    std::vector<float> numbers;
    std::size_t at = 0;
    while (true) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string part = text.substr(at, comma - at);
        char* end = nullptr;
        const float value = std::strtof(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
        numbers.push_back(value);
        if (comma == text.size()) return numbers;
        at = comma + 1;
    }
}

// A pointer pressed at the centre of `id`, moved steadily by (dx, dy) over `seconds` in frames of 1/60 s (the UI
// clock advancing between moves, as a frame loop's would) and let go: a flick at (dx, dy) / seconds.
Result<bool> dragOver(Ui& ui, const std::string& id, float dx, float dy, float seconds) {
    const Result<UiRect> frame = ui.frameOf(id);
    if (!frame) return Error{frame.error()};
    // The pointer moves in framebuffer pixels; the frame and (dx, dy) are in UI units.
    const UiTransform t = ui.transform();
    const float x = (frame.value().x + 0.5f * frame.value().width) * t.scale + t.offsetX;
    const float y = (frame.value().y + 0.5f * frame.value().height) * t.scale + t.offsetY;
    dx *= t.scale;
    dy *= t.scale;
    constexpr double kFrame = 1.0 / 60.0;
    const int steps = std::max(1, static_cast<int>(std::lround(seconds / kFrame)));
    bool changed = ui.handlePointer({PointerEvent::Type::Move, x, y});
    changed = ui.handlePointer({PointerEvent::Type::Press, x, y}) || changed;
    for (int step = 1; step <= steps; ++step) {
        ui.update(static_cast<double>(seconds) / steps);
        const float along = static_cast<float>(step) / static_cast<float>(steps);
        changed = ui.handlePointer({PointerEvent::Type::Move, x + along * dx, y + along * dy}) || changed;
    }
    return ui.handlePointer({PointerEvent::Type::Release, x + dx, y + dy}) || changed;
}

Result<bool> applyAction(Ui& ui, const std::string& action) {
    const std::size_t colon = action.find(':');
    if (colon == std::string::npos) return Error{"action '" + action + "' is not VERB:TARGET"};
    const std::string verb = action.substr(0, colon), target = action.substr(colon + 1);
    if (verb == "set") {
        const std::size_t dot = target.find('.'), equals = target.find('=');
        if (dot == std::string::npos || equals == std::string::npos || equals < dot) {
            return Error{"action '" + action + "' is not set:ID.PROPERTY=VALUE"};
        }
        return ui.setProperty(target.substr(0, dot), target.substr(dot + 1, equals - dot - 1), target.substr(equals + 1));
    }
    if (verb == "focus") {
        if (Result<UiRect> known = ui.frameOf(target); !known) return Error{known.error()};
        for (int step = 0; step < 1000 && ui.focusedId() != target; ++step) ui.handleKey(NavigationKey::Tab);
        if (ui.focusedId() != target) return Error{"widget '" + target + "' takes no keyboard focus"};
        return true;
    }
    if (verb == "hover") return ui.hover(target);
    if (verb == "press") return ui.press(target);
    if (verb == "scroll" || verb == "drag") {
        // scroll:ID=DX,DY and drag:ID=DX,DY,SECONDS: pixels of content motion, as a wheel or a pointer gives them.
        const std::size_t equals = target.find('=');
        const std::optional<std::vector<float>> numbers =
            equals == std::string::npos ? std::nullopt : parseNumbers(target.substr(equals + 1));
        const bool scroll = verb == "scroll";
        if (!numbers || numbers->size() != (scroll ? 2u : 3u) || (!scroll && !((*numbers)[2] > 0.0f))) {
            return Error{"action '" + action + "' is not " +
                         (scroll ? "scroll:ID=DX,DY" : "drag:ID=DX,DY,SECONDS (SECONDS above 0)")};
        }
        const std::string id = target.substr(0, equals);
        if (scroll) return ui.scroll(id, (*numbers)[0], (*numbers)[1]);
        return dragOver(ui, id, (*numbers)[0], (*numbers)[1], (*numbers)[2]);
    }
    if (verb == "type" || verb == "key") {
        // type:ID=TEXT types TEXT into text field ID; key:ID=NAME presses a named key there (Left, Shift+Home, ...).
        const std::size_t equals = target.find('=');
        if (equals == std::string::npos || equals == 0) {
            return Error{"action '" + action + "' is not " + (verb == "type" ? "type:ID=TEXT" : "key:ID=NAME")};
        }
        const std::string id = target.substr(0, equals), value = target.substr(equals + 1);
        if (verb == "type") return ui.type(id, value);
        const Result<KeyEvent> key = parseKeyEvent(value);
        if (!key) return Error{"action '" + action + "'", key.failure()};
        return ui.pressKey(id, key.value());
    }
    return Error{"unknown action '" + verb + "' (hover, press, focus, set, scroll, drag, type, key)"};
}

// "PATH=VALUE": the value read as the type `path` is declared with.
Result<bool> applyData(Ui& ui, const std::string& assignment) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos) return Error{"--data '" + assignment + "' is not PATH=VALUE"};
    const std::string path = assignment.substr(0, equals), text = assignment.substr(equals + 1);
    const Result<UiDataValue> declared = ui.data(path);
    if (!declared) return Error{"--data '" + assignment + "': " + declared.error()};
    const DataType type = typeOf(declared.value());
    std::optional<UiDataValue> value = parseDataValue(type, text);
    if (!value) {
        const std::string typeName(dataTypeName(type));
        return Error{"--data '" + assignment + "': '" + text + "' is not a " + typeName + " ('" + path +
                     "' is declared a " + typeName + ")"};
    }
    return ui.setData(path, std::move(*value));
}

}  // namespace

Result<bool> applyPluginPreviews(Ui& ui) {
    for (const Plugin& plugin : ui.plugins()) {
        for (const auto& [path, value] : plugin.sampleData()) {
            if (!ui.data(path)) continue;  // sample data for a path this UI does not declare
            if (Result<bool> applied = applyData(ui, path + "=" + value); !applied) {
                return Error{"plugin '" + plugin.name() + "' sample data", applied.failure()};
            }
        }
        for (const auto& [name, handler] : plugin.handlers()) ui.registerHandler(name, handler);
    }
    return true;
}

HeadlessScene openHeadlessScene(const SnapshotRequest& request) {
    HeadlessScene scene;
    Result<WidgetRegistry> given = loadedWidgetTypes(request.plugins);
    if (!given) {
        scene.error = given.error();
        return scene;
    }
    UiLoadResult loaded = Ui::loadFile(request.uiPath, given.value(), request.plugins);
    scene.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.ui) return scene;
    Ui& ui = *loaded.ui;
    const PixelSize uiSize = request.size.value_or(ui.declaredSize());
    const auto pixels = [&request](int units) {
        return static_cast<int>(std::lround(static_cast<double>(units) * request.scale));
    };
    const PixelSize size{pixels(uiSize.width), pixels(uiSize.height)};
    ui.layout(size, request.scale);
    if (Result<bool> previewed = applyPluginPreviews(ui); !previewed) {
        scene.error = previewed.error();
        return scene;
    }
    for (const std::string& assignment : request.data) {
        if (Result<bool> applied = applyData(ui, assignment); !applied) {
            scene.error = applied.error();
            return scene;
        }
    }
    for (const std::string& action : request.actions) {
        if (Result<bool> applied = applyAction(ui, action); !applied) {
            scene.error = applied.error();
            return scene;
        }
    }
    ui.update(request.time.value_or(60.0));  // without a time, every transition finished
    // The frame's layout, as the renderer will make it: what runs past its container's edge is said, not hidden.
    ui.layout(size, request.scale);
    for (Diagnostic& overflow : overflowWarnings(UiInternals::tree(ui), request.uiPath)) {
        scene.diagnostics.push_back(std::move(overflow));
    }

    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder::from(ui.lighting())
                                                     .source(request.environment.value_or(ui.lighting().source))
                                                     .orientation(Orientation::fromYawPitchRoll(request.orientation))
                                                     .live(false)  // one capture: a snapshot is one moment
                                                     .build();
    if (!lighting) {
        scene.error = lighting.error();
        return scene;
    }
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(size, request.scale);
    if (!backend) {
        scene.error = backend.error();
        return scene;
    }
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    if (!renderer) {
        scene.error = renderer.error();
        return scene;
    }
    if (request.inspector) {
        const std::shared_ptr<const EnvironmentMaps> maps = lighting.value()->maps();
        renderer.value()->setOverlayText(inspectorLines(*loaded.ui, *maps));
        renderer.value()->setOverlayImage(previewMaps(*maps));
    }
    scene.ui = std::move(loaded.ui);
    scene.lighting = std::move(lighting).value();
    scene.backend = std::move(backend).value();
    scene.renderer = std::move(renderer).value();
    return scene;
}

std::vector<std::string> inspectorLines(const Ui& ui, const EnvironmentMaps& maps) {
    return {previewCaption(maps), glassStepCaption(ui.glassStep(), ui.display().frameBudgetSeconds)};
}

SnapshotResult renderSnapshot(const SnapshotRequest& request) {
    HeadlessScene scene = openHeadlessScene(request);
    SnapshotResult result;
    result.diagnostics = std::move(scene.diagnostics);
    result.error = std::move(scene.error);
    if (!scene.ready()) return result;
    result.backend = scene.backend->description();
    if (Result<bool> drawn = scene.renderer->render(*scene.ui, *scene.lighting); !drawn) {
        result.error = drawn.error();
        return result;
    }
    result.image = scene.renderer->readPixels();
    if (request.inspector) result.inspectorLines = inspectorLines(*scene.ui, *scene.lighting->maps());
    return result;
}

}  // namespace glint
