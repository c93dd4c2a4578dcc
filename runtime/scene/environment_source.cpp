#include "scene/environment_source.h"

#include "capture/camera_environment.h"
#include "lighting/environment_image.h"
#include "lighting/studio_environment.h"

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

}  // namespace

Result<std::unique_ptr<EnvironmentSource>> openEnvironmentSource(const std::string& sourceSpec) {
    if (sourceSpec.empty()) return Error{"empty environment source (use 'default', an image path or a camera source)"};
    if (capture::isCameraSourceSpec(sourceSpec)) return capture::openCameraEnvironment(sourceSpec);
    // The built-ins are generated at the probes' resolution so that they are filtered exactly as a real probe is.
    std::optional<RadianceImage> builtIn = makeBuiltInEnvironment(sourceSpec, 1024, 512);
    Result<RadianceImage> image = builtIn ? Result<RadianceImage>(std::move(*builtIn)) : loadEnvironmentImage(sourceSpec);
    if (!image) return Error{image.error()};
    return std::unique_ptr<EnvironmentSource>(std::make_unique<StaticEnvironmentSource>(sourceSpec, std::move(image.value())));
}

Result<RadianceImage> readEnvironment(const std::string& sourceSpec) {
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(sourceSpec);
    if (!source) return Error{source.error()};
    Result<EnvironmentCapture> captured = source.value()->capture();
    if (!captured) return Error{"environment source '" + sourceSpec + "': " + captured.error()};
    return std::move(captured.value().equirect);
}

}  // namespace glint
