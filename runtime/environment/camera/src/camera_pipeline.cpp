#include "camera/camera_pipeline.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace glint::camera {

PipelineSettings environmentPipelineSettings(const RigDescription& rig, int equirectWidth) {
    PipelineSettings settings;
    settings.rig = rig;
    settings.equirectWidth = equirectWidth;
    settings.dualHeight = 0;
    return settings;
}

Result<CameraPipeline> CameraPipeline::build(const PipelineSettings& settings) {
    StitchSettings stitch;
    stitch.front = settings.rig.front;
    stitch.back = settings.rig.back;
    stitch.fill = settings.fill;
    stitch.equirectWidth = settings.equirectWidth;
    stitch.dualHeight = settings.dualHeight;
    // The maps hold far less detail than a frame (a 256x128 map's texel spans about 15 pixels of a 640x480 frame at
    // 56 degrees), so each camera is read on the coarsest grid that still samples the maps' finest texel twice.
    stitch.frontStride = samplingStride(settings.rig.front, settings.equirectWidth, settings.dualHeight);
    if (settings.rig.back) stitch.backStride = samplingStride(*settings.rig.back, settings.equirectWidth, settings.dualHeight);
    Result<Stitcher> stitcher = Stitcher::build(stitch);
    if (!stitcher) return stitcher.failure();
    if (!(settings.scale.wellExposedWhite > 0.0f) || !(settings.scale.ceiling >= settings.scale.wellExposedWhite)) {
        return Error{"radiance scale needs 0 < wellExposedWhite <= ceiling"};
    }
    if (settings.merge.clipCode < 2 || settings.merge.clipCode > 256) return Error{"merge clip code must be within 2..256"};
    CameraPipeline pipeline;
    pipeline.settings_ = settings;
    pipeline.stitcher_.emplace(std::move(stitcher.value()));
    const auto allocate = [&](CameraFacing facing, CameraBuffers& buffers) {
        const CameraGrid& grid = pipeline.stitcher_->grid(facing);
        buffers.radiance = RadianceImage(grid.width, grid.height);
    };
    allocate(CameraFacing::Front, pipeline.front_);
    if (settings.rig.back) allocate(CameraFacing::Back, pipeline.back_);
    return pipeline;
}

namespace {

// The longest effective exposure (time times gain) of one camera's bracket, or what is wrong with it.
Result<double> longestExposure(const std::vector<RawFrame>& frames, const char* name) {
    if (frames.empty()) return Error{std::string(name) + " camera delivered no frame"};
    if (frames.size() > kMaxExposures) {
        return Error{std::string(name) + " camera delivered " + std::to_string(frames.size()) + " exposures, at most " +
                     std::to_string(kMaxExposures) + " are merged"};
    }
    double longest = 0.0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const RawFrame& frame = frames[i];
        const double seconds = frame.exposureSeconds * frame.analogueGain;
        if (!std::isfinite(seconds) || !(seconds > 0.0)) {
            return Error{std::string(name) + " exposure " + std::to_string(i) + ": exposure " +
                         std::to_string(frame.exposureSeconds) + " s at gain " + std::to_string(frame.analogueGain) +
                         " is not a finite positive value"};
        }
        longest = std::max(longest, seconds);
    }
    return longest;
}

}  // namespace

Result<MergeStats> CameraPipeline::mergeCamera(const std::vector<RawFrame>& frames, const char* name, const CameraModel& camera,
                                               const InverseResponse& response, float brightest, CameraBuffers& buffers) {
    const CameraGrid& grid = stitcher_->grid(camera.facing());
    std::array<Exposure, kMaxExposures> exposures{};
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const RawFrame& frame = frames[i];
        // Named only for an error, so that an update allocates nothing.
        const auto exposure = [&] { return std::string(name) + " exposure " + std::to_string(i); };
        if (frame.width != camera.width() || frame.height != camera.height()) {
            return Error{"frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                         ", the camera is configured for " + std::to_string(camera.width()) + "x" +
                         std::to_string(camera.height())}
                .in(exposure());
        }
        Rgba8Image& codes = buffers.codes[i];
        if (codes.width() != grid.width || codes.height() != grid.height) codes = Rgba8Image(grid.width, grid.height);  // first update
        if (Result<void> decoded = decodeFrame(frame, codes.view(), grid.stride); !decoded) {
            return decoded.failure().in(exposure());
        }
        exposures[i] = {codes.view(), frame.exposureSeconds * frame.analogueGain};
    }
    Result<MergeStats> merged = mergeExposures(std::span<const Exposure>(exposures.data(), frames.size()), response,
                                               settings_.merge, buffers.radiance.view());
    if (!merged) return merged.failure().in(std::string(name) + " camera");
    const auto samples = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
    scaleRadiance(std::span(buffers.radiance.data(), samples), brightest, settings_.scale);
    return merged.value();
}

Result<PipelineStats> CameraPipeline::process(const RigFrames& frames, MutableRadianceView equirect, MutableRadianceView dual) {
    if (equirect.width() != settings_.equirectWidth || equirect.height() != settings_.equirectWidth / 2) {
        return Error{"equirect output is " + std::to_string(equirect.width()) + "x" + std::to_string(equirect.height()) +
                     ", the pipeline makes " + std::to_string(settings_.equirectWidth) + "x" +
                     std::to_string(settings_.equirectWidth / 2)};
    }
    if (!dual.empty() && (dual.width() != 2 * settings_.dualHeight || dual.height() != settings_.dualHeight)) {
        return Error{"dual map is " + std::to_string(dual.width()) + "x" + std::to_string(dual.height()) +
                     (settings_.dualHeight == 0 ? std::string(", the pipeline makes none")
                                                : ", the pipeline makes " + std::to_string(2 * settings_.dualHeight) + "x" +
                                                      std::to_string(settings_.dualHeight))};
    }
    Result<double> frontLongest = longestExposure(frames.front, "front");
    if (!frontLongest) return frontLongest.failure();
    double longestSeconds = frontLongest.value();
    if (settings_.rig.back) {
        Result<double> backLongest = longestExposure(frames.back, "back");
        if (!backLongest) return backLongest.failure();
        longestSeconds = std::max(longestSeconds, backLongest.value());
    }
    // One scale for the rig: both cameras' radiance is per second of exposure, so the longest exposure of either
    // sets the white (hdr_merge.h), and the front and back halves meet without a step in the blend band. It depends
    // on the exposure settings only, so it is known before any pixel is merged.
    PipelineStats stats;
    stats.brightestWellExposed = std::max(brightestWellExposed(longestSeconds, settings_.frontResponse, settings_.merge),
                                          settings_.rig.back ? brightestWellExposed(longestSeconds, settings_.backResponse, settings_.merge) : 0.0f);
    Result<MergeStats> front = mergeCamera(frames.front, "front", settings_.rig.front, settings_.frontResponse,
                                           stats.brightestWellExposed, front_);
    if (!front) return front.failure();
    stats.front = front.value();
    if (settings_.rig.back) {
        Result<MergeStats> back = mergeCamera(frames.back, "back", *settings_.rig.back, settings_.backResponse,
                                              stats.brightestWellExposed, back_);
        if (!back) return back.failure();
        stats.back = back.value();
    }

    const CameraSamples back = settings_.rig.back ? back_.radiance.data() : nullptr;
    stitcher_->stitch(front_.radiance.data(), back, equirect, dual);
    return stats;
}

}  // namespace glint::camera
