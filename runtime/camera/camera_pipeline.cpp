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
    const auto allocate = [&](CameraFacing facing, CameraBuffers& buffers) {
        const std::size_t pixels = pipeline.stitcher_->neededPixels(facing).size();
        buffers.radiance.resize(pixels);
    };
    allocate(CameraFacing::Front, pipeline.front_);
    if (settings.rig.back) allocate(CameraFacing::Back, pipeline.back_);
    return pipeline;
}

namespace {

// Pixels decoded, merged and scaled together, so that their codes and radiance stay in the cache between stages.
constexpr std::size_t kChunkPixels = 8192;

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
    const std::vector<std::uint32_t>& pixels = stitcher_->neededPixels(camera.facing());
    // An MJPEG frame decodes whole (decodePixels), so it is read in one chunk.
    const bool compressed = std::any_of(frames.begin(), frames.end(), [](const RawFrame& f) { return f.format == PixelFormat::Mjpeg; });
    const std::size_t chunk = compressed ? pixels.size() : kChunkPixels;
    for (std::vector<Rgba8>& codes : buffers.codes) codes.resize(std::min(chunk, pixels.size()));
    MergeStats stats;
    for (std::size_t first = 0; first < pixels.size(); first += chunk) {
        const std::span<const std::uint32_t> part = std::span(pixels).subspan(first, std::min(chunk, pixels.size() - first));
        std::array<PixelExposure, kMaxExposures> exposures{};
        for (std::size_t i = 0; i < frames.size(); ++i) {
            Rgba8* codes = buffers.codes[i].data();
            if (Result<bool> decoded = decodePixels(frames[i], camera.width(), camera.height(), part, codes, mjpegScratch_); !decoded) {
                return Error{std::string(name) + " exposure " + std::to_string(i) + ": " + decoded.error()};
            }
            exposures[i] = {codes, frames[i].exposureSeconds * frames[i].analogueGain};
        }
        const std::span<glm::vec3> radiance = std::span(buffers.radiance).subspan(first, part.size());
        Result<MergeStats> merged = mergePixels(std::span<const PixelExposure>(exposures.data(), frames.size()), part.size(),
                                                response, settings_.merge, radiance.data());
        if (!merged) return Error{std::string(name) + " camera: " + merged.error()};
        scaleRadiance(radiance, brightest, settings_.scale);
        stats.pixels += merged.value().pixels;
        stats.rejectedOverExposed += merged.value().rejectedOverExposed;
        stats.overExposedInAll += merged.value().overExposedInAll;
    }
    return stats;
}

Result<PipelineStats> CameraPipeline::process(const RigFrames& frames, MutableRadianceView equirect, MutableRadianceView dual) {
    if (equirect.width() != settings_.equirectWidth || equirect.height() != settings_.equirectWidth / 2) {
        return Error{"equirect output is " + std::to_string(equirect.width()) + "x" + std::to_string(equirect.height()) +
                     ", the pipeline makes " + std::to_string(settings_.equirectWidth) + "x" +
                     std::to_string(settings_.equirectWidth / 2)};
    }
    if (!dual.empty() && (dual.width() != 2 * settings_.dualHeight || dual.height() != settings_.dualHeight)) {
        return Error{"dual map is " + std::to_string(dual.width()) + "x" + std::to_string(dual.height()) +
                     ", the pipeline makes " + std::to_string(2 * settings_.dualHeight) + "x" + std::to_string(settings_.dualHeight)};
    }
    Result<double> frontLongest = longestExposure(frames.front, "front");
    if (!frontLongest) return Error{frontLongest.error()};
    double longestSeconds = frontLongest.value();
    if (settings_.rig.back) {
        Result<double> backLongest = longestExposure(frames.back, "back");
        if (!backLongest) return Error{backLongest.error()};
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
    if (!front) return Error{front.error()};
    stats.front = front.value();
    if (settings_.rig.back) {
        Result<MergeStats> back = mergeCamera(frames.back, "back", *settings_.rig.back, settings_.backResponse,
                                              stats.brightestWellExposed, back_);
        if (!back) return Error{back.error()};
        stats.back = back.value();
    }

    const CameraSamples back = settings_.rig.back ? back_.radiance.data() : nullptr;
    stitcher_->stitchEquirect(front_.radiance.data(), back, equirect);
    if (!dual.empty()) stitcher_->stitchDual(front_.radiance.data(), back, dual);
    return stats;
}

}  // namespace glint::camera
