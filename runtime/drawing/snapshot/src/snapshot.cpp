#include "snapshot/snapshot.h"

#include "lighting/map_preview.h"

namespace glint {

namespace {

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
        for (int step = 0; step < 1000 && ui.focusedId() != target; ++step) ui.handleKey(NavigationKey::Tab);
        if (ui.focusedId() != target) return Error{"no focusable widget with id '" + target + "'"};
        return true;
    }
    if (verb == "hover") return ui.hover(target);
    if (verb == "press") return ui.press(target);
    return Error{"unknown action '" + verb + "' (hover, press, focus, set)"};
}

}  // namespace

HeadlessScene openHeadlessScene(const SnapshotRequest& request) {
    HeadlessScene scene;
    UiLoadResult loaded = Ui::loadFile(request.uiPath);
    scene.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.ui) return scene;
    Ui& ui = *loaded.ui;
    const PixelSize size = request.size.value_or(ui.declaredSize());
    ui.layout(size);
    for (const std::string& action : request.actions) {
        if (Result<bool> applied = applyAction(ui, action); !applied) {
            scene.error = applied.error();
            return scene;
        }
    }
    ui.update(60.0);  // every transition finished

    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder::from(ui.lighting())
                                                     .source(request.environment.value_or(ui.lighting().source))
                                                     .orientation(Orientation::fromYawPitchRoll(request.orientation))
                                                     .live(false)  // one capture: a snapshot is one moment
                                                     .build();
    if (!lighting) {
        scene.error = lighting.error();
        return scene;
    }
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(size);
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
        renderer.value()->setOverlayText({previewCaption(*maps)});
        renderer.value()->setOverlayImage(previewMaps(*maps));
    }
    scene.ui = std::move(loaded.ui);
    scene.lighting = std::move(lighting).value();
    scene.backend = std::move(backend).value();
    scene.renderer = std::move(renderer).value();
    return scene;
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
    return result;
}

}  // namespace glint
