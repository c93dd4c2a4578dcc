#include "capture/camera_environment.h"

#include "camera/frame_preview.h"

#include "capture/fault_injection.h"
#include "capture/frame_set.h"
#include "capture/libcamera_rig.h"
#include "capture/opencv_capture.h"
#include "capture/virtual_rig.h"

#include <cmath>

namespace glint::capture {

bool isCameraSourceSpec(const std::string& sourceSpec) {
    for (const char* kind : {"virtual:", "frames:", "video:", "v4l2:", "faults:"}) {
        if (sourceSpec.rfind(kind, 0) == 0) return true;
    }
    return sourceSpec == "libcamera" || sourceSpec.rfind("libcamera:", 0) == 0 || sourceSpec.rfind("libcamera?", 0) == 0;
}

Result<std::unique_ptr<RigSource>> openRigSource(const std::string& sourceSpec) {
    if (sourceSpec.rfind("faults:", 0) == 0) {
        const std::size_t bar = sourceSpec.find('|');
        if (bar == std::string::npos) return Error{"source '" + sourceSpec + "': expected faults:PLAN|INNER"};
        Result<std::vector<FaultEvent>> plan = parseFaultPlan(sourceSpec.substr(7, bar - 7));
        if (!plan) return Error{"source '" + sourceSpec + "': " + plan.error()};
        Result<std::unique_ptr<RigSource>> inner = openRigSource(sourceSpec.substr(bar + 1));
        if (!inner) return inner;
        return std::unique_ptr<RigSource>(std::make_unique<FaultInjectingRig>(std::move(inner.value()), std::move(plan.value())));
    }
    Result<SourceSpec> spec = parseSourceSpec(sourceSpec);
    if (!spec) return Error{spec.error()};
    const std::string& kind = spec.value().kind;
    if (kind == "virtual") {
        Result<std::unique_ptr<VirtualRig>> rig = VirtualRig::open(spec.value());
        if (!rig) return Error{rig.error()};
        return std::unique_ptr<RigSource>(std::move(rig.value()));
    }
    if (kind == "frames") {
        Result<std::unique_ptr<FrameSetSource>> rig = FrameSetSource::open(spec.value());
        if (!rig) return Error{rig.error()};
        return std::unique_ptr<RigSource>(std::move(rig.value()));
    }
    if (kind == "video" || kind == "v4l2") return openOpenCvRig(spec.value());
    if (kind == "libcamera") return openLibcameraRig(spec.value());
    return Error{"'" + sourceSpec + "' is not a camera source (virtual:, frames:, video:, v4l2:, libcamera, faults:)"};
}

Result<camera::PipelineSettings> pipelineSettingsFor(const SourceSpec& spec, const RigSource& rig) {
    Result<int> map = spec.intOption("map", 256, 16, 4096);
    if (!map) return Error{map.error()};
    if (map.value() % 2 != 0) return Error{"source '" + spec.text + "': map width must be even"};
    camera::PipelineSettings settings = camera::environmentPipelineSettings(rig.rig(), map.value());
    Result<camera::FillMethod> fill = camera::parseFillMethod(spec.option("fill").value_or("mirror"));
    if (!fill) return Error{"source '" + spec.text + "': " + fill.error()};
    settings.fill = fill.value();
    const std::optional<std::string> profile = spec.option("profile") ? spec.option("profile") : rig.responseProfile();
    if (profile) {
        Result<camera::InverseResponse> response = camera::responseFromSpec(*profile);
        if (!response) return Error{"source '" + spec.text + "': " + response.error()};
        settings.frontResponse = response.value();
        settings.backResponse = response.value();
    }
    const std::string highlights = spec.option("highlights").value_or("compress");
    if (highlights == "compress") settings.scale.highlights = camera::RadianceScale::Highlights::Compress;
    else if (highlights == "clip") settings.scale.highlights = camera::RadianceScale::Highlights::Clip;
    else if (highlights == "keep") settings.scale.highlights = camera::RadianceScale::Highlights::Keep;
    else return Error{"source '" + spec.text + "': highlights=" + highlights + " is not compress, clip or keep"};
    return settings;
}

CameraEnvironmentSource::CameraEnvironmentSource(std::unique_ptr<RigSource> rig, camera::CameraPipeline pipeline, std::string description)
    : rig_(std::move(rig)), pipeline_(std::move(pipeline)), description_(std::move(description)) {}

Result<EnvironmentCapture> CameraEnvironmentSource::capture() {
    Result<camera::RigFrames> frames = rig_->grab();
    if (!frames) return Error{frames.error()};
    EnvironmentCapture captured;
    captured.equirect = RadianceImage(pipeline_.settings().equirectWidth, pipeline_.settings().equirectWidth / 2);
    Result<camera::PipelineStats> stats = pipeline_.process(frames.value(), captured.equirect.view(), MutableRadianceView());
    if (!stats) return Error{stats.error()};
    stats_ = stats.value();
    for (int y = 0; y < captured.equirect.height(); ++y) {
        for (int x = 0; x < captured.equirect.width(); ++x) {
            const glm::vec3 v = captured.equirect.at(x, y);
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
                return Error{"non-finite radiance at equirect texel (" + std::to_string(x) + ", " + std::to_string(y) + ")"};
            }
        }
    }
    captured.capturedAt = frames.value().capturedAt;
    captured.timestampSeconds = frames.value().timestampSeconds;
    captured.sequence = frames.value().sequence;
    captured.cameraInputs = camera::previewFrames(frames.value());
    return captured;
}

Result<std::unique_ptr<CameraEnvironmentSource>> openCameraEnvironmentSource(const std::string& sourceSpec) {
    Result<std::unique_ptr<RigSource>> rig = openRigSource(sourceSpec);
    if (!rig) return Error{rig.error()};
    // Pipeline options live on the innermost source string (after a fault plan's '|').
    const std::size_t bar = sourceSpec.rfind('|');
    Result<SourceSpec> spec = parseSourceSpec(bar == std::string::npos ? sourceSpec : sourceSpec.substr(bar + 1));
    if (!spec) return Error{spec.error()};
    Result<camera::PipelineSettings> settings = pipelineSettingsFor(spec.value(), *rig.value());
    if (!settings) return Error{settings.error()};
    Result<camera::CameraPipeline> pipeline = camera::CameraPipeline::build(settings.value());
    if (!pipeline) return Error{"source '" + sourceSpec + "': " + pipeline.error()};
    return std::make_unique<CameraEnvironmentSource>(std::move(rig.value()), std::move(pipeline.value()), sourceSpec);
}

Result<std::unique_ptr<EnvironmentSource>> openCameraEnvironment(const std::string& sourceSpec) {
    Result<std::unique_ptr<CameraEnvironmentSource>> source = openCameraEnvironmentSource(sourceSpec);
    if (!source) return Error{source.error()};
    return std::unique_ptr<EnvironmentSource>(std::move(source.value()));
}

}  // namespace glint::capture
