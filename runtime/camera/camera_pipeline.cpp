#include "camera/camera_pipeline.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace glint::camera {

Result<CameraPipeline> CameraPipeline::build(const PipelineSettings& settings) {
    StitchSettings stitch;
    stitch.front = settings.rig.front;
    stitch.back = settings.rig.back;
    stitch.fill = settings.fill;
    stitch.equirectWidth = settings.equirectWidth;
    stitch.dualHeight = settings.dualHeight;
    Result<Stitcher> stitcher = Stitcher::build(stitch);
    if (!stitcher) return Error{stitcher.error()};
    if (!(settings.scale.wellExposedWhite > 0.0f) || !(settings.scale.ceiling >= settings.scale.wellExposedWhite)) {
        return Error{"radiance scale needs 0 < wellExposedWhite <= ceiling"};
    }
    if (settings.merge.clipCode < 2 || settings.merge.clipCode > 256) return Error{"merge clip code must be within 2..256"};
    CameraPipeline pipeline;
    pipeline.settings_ = settings;
    pipeline.stitcher_.emplace(std::move(stitcher.value()));
    int largestWidth = settings.rig.front.width(), largestHeight = settings.rig.front.height();
    if (settings.rig.back) {
        largestWidth = std::max(largestWidth, settings.rig.back->width());
        largestHeight = std::max(largestHeight, settings.rig.back->height());
    }
    pipeline.frontRadiance_ = RadianceImage(settings.rig.front.width(), settings.rig.front.height());
    if (settings.rig.back) pipeline.backRadiance_ = RadianceImage(settings.rig.back->width(), settings.rig.back->height());
    for (Rgba8Image& image : pipeline.decoded_) image = Rgba8Image(largestWidth, largestHeight);
    return pipeline;
}

Result<MergeStats> CameraPipeline::mergeCamera(const std::vector<RawFrame>& frames, const char* name,
                                               const InverseResponse& response, RadianceImage& radiance,
                                               double& longestSeconds) {
    if (frames.empty()) return Error{std::string(name) + " camera delivered no frame"};
    if (frames.size() > kMaxExposures) {
        return Error{std::string(name) + " camera delivered " + std::to_string(frames.size()) + " exposures, at most " +
                     std::to_string(kMaxExposures) + " are merged"};
    }
    std::array<Exposure, kMaxExposures> exposures{};
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const RawFrame& frame = frames[i];
        const double seconds = frame.exposureSeconds * frame.analogueGain;
        if (!std::isfinite(seconds) || !(seconds > 0.0)) {
            return Error{std::string(name) + " exposure " + std::to_string(i) + ": exposure " +
                         std::to_string(frame.exposureSeconds) + " s at gain " + std::to_string(frame.analogueGain) +
                         " is not a finite positive value"};
        }
        ImageView<Rgba8> target(decoded_[i].data(), radiance.width(), radiance.height(), radiance.width());
        if (Result<bool> decoded = decodeFrame(frame, target); !decoded) {
            return Error{std::string(name) + " exposure " + std::to_string(i) + ": " + decoded.error()};
        }
        exposures[i] = {target, seconds};
        longestSeconds = std::max(longestSeconds, seconds);
    }
    Result<MergeStats> merged = mergeExposures(std::span<const Exposure>(exposures.data(), frames.size()), response,
                                               settings_.merge, radiance.view());
    if (!merged) return Error{std::string(name) + " camera: " + merged.error()};
    return merged;
}

Result<PipelineStats> CameraPipeline::process(const RigFrames& frames, MutableRadianceView equirect, MutableRadianceView dual) {
    if (equirect.width() != settings_.equirectWidth || equirect.height() != settings_.equirectWidth / 2) {
        return Error{"equirect output is " + std::to_string(equirect.width()) + "x" + std::to_string(equirect.height()) +
                     ", the pipeline makes " + std::to_string(settings_.equirectWidth) + "x" +
                     std::to_string(settings_.equirectWidth / 2)};
    }
    if (settings_.rig.back && frames.back.empty()) return Error{"back camera delivered no frame"};
    PipelineStats stats;
    double longestSeconds = 0.0;
    Result<MergeStats> front = mergeCamera(frames.front, "front", settings_.frontResponse, frontRadiance_, longestSeconds);
    if (!front) return Error{front.error()};
    stats.front = front.value();
    if (settings_.rig.back) {
        Result<MergeStats> back = mergeCamera(frames.back, "back", settings_.backResponse, backRadiance_, longestSeconds);
        if (!back) return Error{back.error()};
        stats.back = back.value();
    }
    // One scale for the rig: both cameras' radiance is per second of exposure, so the longest exposure of either
    // sets the white (hdr_merge.h), and the front and back halves meet without a step in the blend band.
    stats.brightestWellExposed = std::max(brightestWellExposed(longestSeconds, settings_.frontResponse, settings_.merge),
                                          settings_.rig.back ? brightestWellExposed(longestSeconds, settings_.backResponse, settings_.merge) : 0.0f);
    scaleRadiance(frontRadiance_.view(), stats.brightestWellExposed, settings_.scale, frontRadiance_.view());
    if (settings_.rig.back) scaleRadiance(backRadiance_.view(), stats.brightestWellExposed, settings_.scale, backRadiance_.view());

    const RadianceView backView = settings_.rig.back ? backRadiance_.view() : RadianceView{};
    if (Result<bool> stitched = stitcher_->stitchEquirect(frontRadiance_.view(), backView, equirect); !stitched) {
        return Error{stitched.error()};
    }
    if (!dual.empty()) {
        if (Result<bool> stitched = stitcher_->stitchDual(frontRadiance_.view(), backView, dual); !stitched) {
            return Error{stitched.error()};
        }
    }
    return stats;
}

}  // namespace glint::camera
