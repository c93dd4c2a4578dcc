#pragma once
// An environment source made of a camera rig and the camera pipeline: each capture grabs one bracket per camera,
// merges, scales and stitches it into the equirect map the lighting filters. (The dual-hemisphere map is not
// stitched: nothing downstream reads it, and it would cost every update a second stitch.)
#include "capture/rig_source.h"
#include "source/environment_source.h"
#include "source/source_spec.h"

#include <memory>
#include <string>

namespace glint::capture {

// Pipeline options every camera source takes, read from the camera source under any fault plans:
// fill=stretch|mirror|blur (default mirror), map=W (equirect width, default 256), profile=PATH|srgb|gamma:G (how
// frames are linearised; default the source's own profile or sRGB), highlights=compress|clip|keep.
Result<camera::PipelineSettings> pipelineSettingsFor(const SourceSpec& spec, const RigSource& rig);

class CameraEnvironmentSource final : public EnvironmentSource {
public:
    CameraEnvironmentSource(std::unique_ptr<RigSource> rig, camera::CameraPipeline pipeline, std::string description);

    // A failed grab or a frame the pipeline rejects is an error; so is a non-finite radiance in the result.
    Result<EnvironmentCapture> capture() override;
    std::string describe() const override { return description_ + " [" + rig_->describe() + "]"; }
    bool live() const override { return true; }

    RigSource& rig() { return *rig_; }
    const camera::PipelineStats& lastStats() const { return stats_; }

private:
    std::unique_ptr<RigSource> rig_;
    camera::CameraPipeline pipeline_;
    std::string description_;
    camera::PipelineStats stats_;
};

// A camera source (SourceSpec::camera()): "virtual:...", "frames:...", "video:...", "v4l2:...", "libcamera[...]",
// or "faults:PLAN|SOURCE" around one. The string form parses it first (source/source_spec.h).
Result<std::unique_ptr<CameraEnvironmentSource>> openCameraEnvironmentSource(const SourceSpec& spec);
Result<std::unique_ptr<CameraEnvironmentSource>> openCameraEnvironmentSource(const std::string& sourceSpec);

}  // namespace glint::capture
