#pragma once
// The camera pipeline of seed Figure 4.3, composed from the stages: decode -> merge (inverse response, rejection,
// hat weights) -> radiance scale -> stitch. One `process` call is one environment update. Every stage runs only at
// the pixels of each camera's grid (Stitcher::grid: every stride-th pixel, the stride chosen from the map sizes by
// samplingStride), and buffers are allocated once.
#include "camera/camera_model.h"
#include "camera/frame_decode.h"
#include "camera/hdr_merge.h"
#include "camera/response.h"
#include "camera/stitch.h"

#include <glint/Image.h>
#include <glint/Orientation.h>
#include <glint/Result.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace glint::camera {

// One update's frames: the exposure bracket of each camera (seed: front short + long, back one), with the
// device orientation they were taken at.
struct RigFrames {
    std::vector<RawFrame> front;
    std::vector<RawFrame> back;  // empty for a one-camera rig
    Orientation capturedAt;
    double timestampSeconds = 0.0;
    std::uint64_t sequence = 0;
};

// The rig's geometry: what a source knows about its cameras.
struct RigDescription {
    CameraModel front;
    std::optional<CameraModel> back;
};

struct PipelineSettings {
    RigDescription rig;
    InverseResponse frontResponse = InverseResponse::srgb();
    InverseResponse backResponse = InverseResponse::srgb();
    MergeSettings merge;
    RadianceScale scale;
    FillMethod fill = FillMethod::Mirror;
    int equirectWidth = 256;
    int dualHeight = 128;  // 0: no dual map; the cameras' grids then only have to resolve the equirect map
};

// The settings of a pipeline that makes the environment the lighting filters: the equirect map only, no dual map
// (nothing reads one, and resolving it too would read every camera on a finer grid). Camera sources
// (capture/camera_environment.h) and Lighting::submitCameraFrames both start from these.
PipelineSettings environmentPipelineSettings(const RigDescription& rig, int equirectWidth);

struct PipelineStats {
    MergeStats front;
    MergeStats back;
    float brightestWellExposed = 0.0f;  // the radiance that became RadianceScale::wellExposedWhite
};

class CameraPipeline {
public:
    static Result<CameraPipeline> build(const PipelineSettings& settings);

    // Writes the equirect map (equirectWidth x equirectWidth/2) and, when `dual` is not empty, the dual map
    // (2 dualHeight x dualHeight). A frame of the wrong size, a short or corrupt frame, a bad exposure time or a
    // missing camera is an error naming the camera and exposure; the outputs are then left as they were.
    Result<PipelineStats> process(const RigFrames& frames, MutableRadianceView equirect, MutableRadianceView dual = {});

    const PipelineSettings& settings() const { return settings_; }

private:
    // One camera's buffers on its grid: the codes of each exposure and the scaled radiance.
    struct CameraBuffers {
        std::array<Rgba8Image, kMaxExposures> codes;
        RadianceImage radiance;
    };
    // Decodes, merges and scales one camera's grid.
    Result<MergeStats> mergeCamera(const std::vector<RawFrame>& frames, const char* name, const CameraModel& camera,
                                   const InverseResponse& response, float brightest, CameraBuffers& buffers);

    PipelineSettings settings_;
    std::optional<Stitcher> stitcher_;
    CameraBuffers front_;
    CameraBuffers back_;
};

}  // namespace glint::camera
