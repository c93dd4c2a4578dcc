#include "snapshot/snapshot.h"

#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

namespace glint {

SnapshotResult renderSnapshot(const SnapshotRequest& request) {
    SnapshotResult result;
    UiLoadResult loaded = Ui::loadFile(request.uiPath);
    result.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.ui) return result;
    Ui& ui = *loaded.ui;

    const LightingDeclaration& declared = ui.lighting();
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder()
                                                     .source(request.environment.value_or(declared.source))
                                                     .reflectionWidth(declared.reflectionWidth)
                                                     .specularLevels(declared.specularLevels)
                                                     .diffuseMethod(declared.diffuseMethod)
                                                     .orientation(Orientation::fromYawPitchRoll(request.orientation))
                                                     .build();
    if (!lighting) {
        result.error = lighting.error();
        return result;
    }

    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(request.size.value_or(ui.declaredSize()));
    if (!backend) {
        result.error = backend.error();
        return result;
    }
    result.backend = backend.value()->description();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    if (!renderer) {
        result.error = renderer.error();
        return result;
    }
    if (Result<bool> drawn = renderer.value()->render(ui, *lighting.value()); !drawn) {
        result.error = drawn.error();
        return result;
    }
    result.image = renderer.value()->readPixels();
    return result;
}

}  // namespace glint
