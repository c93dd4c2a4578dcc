#include "capture/camera_environment.h"

#include "camera/frame_preview.h"

#include "fault_injection.h"
#include "capture/frame_set.h"
#include "libcamera_rig.h"
#include "opencv_capture.h"
#include "virtual_rig.h"

#include <cmath>

namespace glint::capture {

Result<std::unique_ptr<RigSource>> openRigSource(const SourceSpec& spec) {
    switch (spec.kind) {
        case SourceKind::Faults: {
            Result<std::vector<FaultEvent>> plan = parseFaultPlan(spec.faultPlan);
            if (!plan) return spec.error(plan.failure());
            Result<std::unique_ptr<RigSource>> inner = openRigSource(*spec.inner);
            if (!inner) return inner;
            return std::unique_ptr<RigSource>(std::make_unique<FaultInjectingRig>(std::move(inner.value()), std::move(plan.value())));
        }
        case SourceKind::Virtual: {
            Result<std::unique_ptr<VirtualRig>> rig = VirtualRig::open(spec);
            if (!rig) return rig.failure();
            return std::unique_ptr<RigSource>(std::move(rig.value()));
        }
        case SourceKind::Frames: {
            Result<std::unique_ptr<FrameSetSource>> rig = FrameSetSource::open(spec);
            if (!rig) return rig.failure();
            return std::unique_ptr<RigSource>(std::move(rig.value()));
        }
        case SourceKind::Video:
        case SourceKind::V4l2: return openOpenCvRig(spec);
        case SourceKind::Libcamera: return openLibcameraRig(spec);
        case SourceKind::BuiltIn:
        case SourceKind::Image: break;
    }
    return Error{"'" + spec.text + "' is not a camera source (virtual:, frames:, video:, v4l2:, libcamera, faults:)"};
}

Result<std::unique_ptr<RigSource>> openRigSource(const std::string& sourceSpec) {
    Result<SourceSpec> spec = parseSourceSpec(sourceSpec);
    if (!spec) return spec.failure();
    return openRigSource(spec.value());
}

Result<camera::PipelineSettings> pipelineSettingsFor(const SourceSpec& given, const RigSource& rig) {
    const SourceSpec& spec = given.rig();
    Result<int> map = spec.intOption("map", 256, 16, 4096);
    if (!map) return map.failure();
    if (map.value() % 2 != 0) return spec.error("map width must be even");
    camera::PipelineSettings settings = camera::environmentPipelineSettings(rig.rig(), map.value());
    Result<camera::FillMethod> fill = camera::parseFillMethod(spec.option("fill").value_or("mirror"));
    if (!fill) return spec.error(fill.failure());
    settings.fill = fill.value();
    const std::optional<std::string> profile = spec.option("profile") ? spec.option("profile") : rig.responseProfile();
    if (profile) {
        Result<camera::InverseResponse> response = camera::responseFromSpec(*profile);
        if (!response) return spec.error(response.failure());
        settings.frontResponse = response.value();
        settings.backResponse = response.value();
    }
    const std::string highlights = spec.option("highlights").value_or("compress");
    if (highlights == "compress") settings.scale.highlights = camera::RadianceScale::Highlights::Compress;
    else if (highlights == "clip") settings.scale.highlights = camera::RadianceScale::Highlights::Clip;
    else if (highlights == "keep") settings.scale.highlights = camera::RadianceScale::Highlights::Keep;
    else return spec.error("highlights=" + highlights + " is not compress, clip or keep");
    return settings;
}

CameraEnvironmentSource::CameraEnvironmentSource(std::unique_ptr<RigSource> rig, camera::CameraPipeline pipeline, std::string description)
    : rig_(std::move(rig)), pipeline_(std::move(pipeline)), description_(std::move(description)) {}

Result<EnvironmentCapture> CameraEnvironmentSource::capture() {
    Result<camera::RigFrames> frames = rig_->grab();
    if (!frames) return frames.failure();
    EnvironmentCapture captured;
    captured.equirect = RadianceImage(pipeline_.settings().equirectWidth, pipeline_.settings().equirectWidth / 2);
    Result<camera::PipelineStats> stats = pipeline_.process(frames.value(), captured.equirect.view(), MutableRadianceView());
    if (!stats) return stats.failure();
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

Result<std::unique_ptr<CameraEnvironmentSource>> openCameraEnvironmentSource(const SourceSpec& spec) {
    Result<std::unique_ptr<RigSource>> rig = openRigSource(spec);
    if (!rig) return rig.failure();
    Result<camera::PipelineSettings> settings = pipelineSettingsFor(spec, *rig.value());
    if (!settings) return settings.failure();
    Result<camera::CameraPipeline> pipeline = camera::CameraPipeline::build(settings.value());
    if (!pipeline) return spec.error(pipeline.failure());
    return std::make_unique<CameraEnvironmentSource>(std::move(rig.value()), std::move(pipeline.value()), spec.text);
}

Result<std::unique_ptr<CameraEnvironmentSource>> openCameraEnvironmentSource(const std::string& sourceSpec) {
    Result<SourceSpec> spec = parseSourceSpec(sourceSpec);
    if (!spec) return spec.failure();
    return openCameraEnvironmentSource(spec.value());
}

}  // namespace glint::capture
