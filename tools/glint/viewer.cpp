#include "viewer.h"

#include <glint/Renderer.h>

#include "file_watch.h"
#include "io/png_image.h"
#include "lighting/map_preview.h"
#include "snapshot/snapshot.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace glint::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr float kDegreesPerDragPixel = 0.25f;
// With nothing new to draw the loop waits up to a 60 Hz frame for input before it looks at the UI's files, the
// clock and the lighting again: input wakes it at once, and an edit or a live map set shows within a frame's time.
constexpr double kIdleWaitSeconds = 1.0 / 60.0;
constexpr float kDegreesPerArrowKey = 5.0f;

// What a Lighting is built from; the exposure and the tone map are read every frame and need no new one.
bool sameLightingBuild(const LightingDeclaration& a, const LightingDeclaration& b) {
    return a.source == b.source && a.reflectionWidth == b.reflectionWidth && a.specularLevels == b.specularLevels &&
           a.diffuseMethod == b.diffuseMethod;
}

std::vector<std::string> diagnosticLines(const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> lines;
    for (const Diagnostic& d : diagnostics) {
        const std::string text = formatDiagnostic(d);
        lines.push_back(text.substr(0, text.find('\n')));
    }
    return lines;
}

}  // namespace

int runViewer(Ui& ui, std::unique_ptr<Lighting> lighting, WindowBackend& window, const ViewerOptions& options) {
    Result<std::unique_ptr<Renderer>> created = Renderer::create(window);
    if (!created) {
        std::fprintf(stderr, "glint view: %s\n", created.error().c_str());
        return 1;
    }
    Renderer& renderer = *created.value();
    YawPitchRollDegrees angles;
    std::vector<std::string> diagnostics;
    bool inspector = false;
    std::uint64_t previewedGeneration = 0;  // the map set the inspector's picture shows; 0: none shown
    int screenshots = 0;
    FileWatch watch;
    watch.watch(ui.sourceFiles());
    bool lightingStale = false;  // the image the lighting was built from changed, and no rebuild has worked yet
    const Clock::time_point start = Clock::now();
    Clock::time_point last = start, statsSince = start;
    int framesSinceStats = 0;
    double framesPerSecond = 0.0;
    bool drewLast = true;
    ui.setClipboard(window.clipboard());

    // Frames are drawn only when they would change (Renderer::renderIfChanged): an idle UI costs no GPU time.
    for (int frame = 0; window.pollEvents(drewLast ? 0.0 : kIdleWaitSeconds) && (options.maxFrames == 0 || frame < options.maxFrames);
         ++frame) {
        const Clock::time_point now = Clock::now();
        const double seconds = std::chrono::duration<double>(now - start).count();
        ui.update(std::chrono::duration<double>(now - last).count());
        last = now;

        // Live editing: an edit of any file the UI was built from reloads it. A good edit replaces the UI, a bad
        // one keeps the last good UI and shows why; pictures, maps and models are read again either way.
        if (const std::vector<std::string> edited = watch.changed(); !edited.empty()) {
            const LightingDeclaration before = ui.lighting();
            lightingStale |= std::find(edited.begin(), edited.end(), before.source) != edited.end();
            const std::vector<Diagnostic> reloaded = ui.reload();
            for (const Diagnostic& d : reloaded) std::fputs(formatDiagnostic(d).c_str(), stderr);
            const bool good = !hasErrors(reloaded);
            std::fprintf(stderr, "glint view: %s changed: %s\n", edited.front().c_str(),
                         good ? "reloaded" : "kept the last good UI");
            diagnostics = good ? std::vector<std::string>{} : diagnosticLines(reloaded);
            renderer.reloadFiles();
            watch.watch(ui.sourceFiles());
            if (good && (lightingStale || !sameLightingBuild(before, ui.lighting()))) {
                Result<std::unique_ptr<Lighting>> rebuilt = options.buildLighting(ui.lighting());
                if (rebuilt) {
                    lighting = std::move(rebuilt.value());
                    lightingStale = false;
                    previewedGeneration = 0;
                } else {
                    std::fprintf(stderr, "glint view: %s (kept the last lighting)\n", rebuilt.error().c_str());
                    diagnostics.push_back(rebuilt.error());
                }
            }
        }

        const WindowInput& input = window.input();
        bool screenshot = false;
        ui.layout(window.framebufferSize(), window.devicePixelRatio());
        angles.yaw -= input.orbitDx * kDegreesPerDragPixel;
        angles.pitch -= input.orbitDy * kDegreesPerDragPixel;
        // In the order they came, so that what is typed before a click goes where the focus was.
        for (const WindowEvent& event : input.events) {
            if (const PointerEvent* pointer = std::get_if<PointerEvent>(&event)) {
                ui.handlePointer(*pointer);
                continue;
            }
            if (const WheelEvent* wheel = std::get_if<WheelEvent>(&event)) {
                ui.handleWheel(*wheel);
                continue;
            }
            if (const std::string* text = std::get_if<std::string>(&event)) {
                ui.handleText(*text);
                continue;
            }
            const KeyEvent& key = std::get<KeyEvent>(event);
            // Escape leaves; S and I are the viewer's own only while no text field takes the letters.
            if (key.key == Key::Escape) return 0;
            const bool typing = ui.wantsText();
            if (ui.handleKey(key)) continue;
            if (key.modifiers != KeyModifiers::None || typing) continue;
            switch (key.key) {
                // Arrows step a focused slider or scroll the focused scroll view; when the UI takes none they
                // turn the device.
                case Key::Left: angles.yaw += kDegreesPerArrowKey; break;
                case Key::Right: angles.yaw -= kDegreesPerArrowKey; break;
                case Key::Up: angles.pitch += kDegreesPerArrowKey; break;
                case Key::Down: angles.pitch -= kDegreesPerArrowKey; break;
                case Key::I:
                    inspector = !inspector;
                    if (!inspector) renderer.setOverlayImage({});
                    previewedGeneration = 0;
                    break;
                case Key::S: screenshot = true; break;
                default: break;
            }
        }
        const std::optional<Orientation> sensed = options.orientationSource ? options.orientationSource(seconds)
                                                                            : std::nullopt;
        lighting->setOrientation(sensed ? *sensed : Orientation::fromYawPitchRoll(angles));

        std::vector<std::string> overlay = diagnostics;
        if (inspector) {
            // The line names the maps; the picture at the bottom-left shows them, redrawn when a new set lands.
            const std::shared_ptr<const EnvironmentMaps> maps = lighting->maps();
            char line[200];
            std::snprintf(line, sizeof line, "%.1f fps | yaw %.0f pitch %.0f | %s%s | set #%llu",
                          framesPerSecond, angles.yaw, angles.pitch, lighting->sourceSpec().c_str(),
                          lighting->updating() ? " (live)" : "", static_cast<unsigned long long>(maps->generation));
            overlay.emplace_back(line);
            for (std::string& inspected : inspectorLines(ui, *maps)) overlay.push_back(std::move(inspected));
            if (maps->generation != previewedGeneration) {
                renderer.setOverlayImage(previewMaps(*maps));
                previewedGeneration = maps->generation;
            }
        }
        renderer.setOverlayText(std::move(overlay));
        // The window backend keeps the last frame offscreen: a screenshot reads it, and a window whose content
        // was lost is shown it again without drawing.
        const Result<bool> drawn = renderer.renderIfChanged(ui, *lighting);
        if (!drawn) {
            std::fprintf(stderr, "glint view: %s\n", drawn.error().c_str());
            return 1;
        }
        if (screenshot) {
            const std::string path = options.screenshotPrefix + "-" + std::to_string(++screenshots) + ".png";
            const Result<bool> written = writePng(renderer.readPixels(), path);
            std::fprintf(stderr, "glint view: %s\n", written ? ("wrote " + path).c_str() : written.error().c_str());
        }
        drewLast = drawn.value();
        if (drewLast || input.exposed) window.present();
        if (drewLast) {
            ++framesSinceStats;
            // The frame's work, from the events to the present (not the wait for events before it), is what
            // <ui frame-budget> holds glass to.
            ui.recordFrameTime(std::chrono::duration<double>(Clock::now() - now).count());
        }

        const double statsSeconds = std::chrono::duration<double>(now - statsSince).count();
        if (statsSeconds >= 1.0) {
            framesPerSecond = framesSinceStats / statsSeconds;
            char title[160];
            std::snprintf(title, sizeof title, "Glint - %s - %.1f fps", options.uiPath.c_str(), framesPerSecond);
            window.setTitle(title);
            framesSinceStats = 0;
            statsSince = now;
        }
    }
    return 0;
}

}  // namespace glint::cli
