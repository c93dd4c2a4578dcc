#include "scene/environment_source.h"

#include "capture/camera_environment.h"
#include "lighting/environment_image.h"
#include "lighting/studio_environment.h"
#include "source/source_spec.h"

namespace glint {
namespace {

// The studio and image files: captured once at open, the same environment every time, at rest (R0 = I).
class StaticEnvironmentSource final : public EnvironmentSource {
public:
    StaticEnvironmentSource(std::string spec, RadianceImage image) : spec_(std::move(spec)), image_(std::move(image)) {}
    Result<EnvironmentCapture> capture() override { return EnvironmentCapture{image_, Orientation{}, 0.0, 0, {}}; }
    std::string describe() const override { return spec_; }

private:
    std::string spec_;
    RadianceImage image_;
};

Result<std::unique_ptr<EnvironmentSource>> openParsed(const SourceSpec& spec) {
    if (spec.camera()) {
        Result<std::unique_ptr<capture::CameraEnvironmentSource>> camera = capture::openCameraEnvironmentSource(spec);
        if (!camera) return camera.failure();
        return std::unique_ptr<EnvironmentSource>(std::move(camera.value()));
    }
    // The built-ins are generated at the probes' resolution so that they are filtered exactly as a real probe is.
    std::optional<RadianceImage> builtIn;
    if (spec.kind == SourceKind::BuiltIn) builtIn = makeBuiltInEnvironment(spec.targets.front(), 1024, 512);
    if (spec.kind == SourceKind::BuiltIn && !builtIn) return spec.error("no such built-in environment");
    Result<RadianceImage> image = builtIn ? Result<RadianceImage>(std::move(*builtIn)) : loadEnvironmentImage(spec.targets.front());
    if (!image) return image.failure();
    return std::unique_ptr<EnvironmentSource>(std::make_unique<StaticEnvironmentSource>(spec.text, std::move(image.value())));
}

}  // namespace

Result<std::unique_ptr<EnvironmentSource>> openEnvironmentSource(const std::string& sourceSpec) {
    Result<SourceSpec> spec = parseSourceSpec(sourceSpec);
    if (!spec) return spec.failure();
    return openParsed(spec.value());
}

Result<RadianceImage> readEnvironment(const std::string& sourceSpec) {
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(sourceSpec);
    if (!source) return source.failure();
    Result<EnvironmentCapture> captured = source.value()->capture();
    if (!captured) return captured.failure().in("environment source '" + sourceSpec + "'");
    return std::move(captured.value().equirect);
}

}  // namespace glint
