#pragma once
// virtual:PROBE.hdr: a simulated dual-camera rig looking into a real HDR probe, the ground truth for the camera
// pipeline. Each camera is a pinhole with its own field of view; a frame is the probe's radiance through that
// camera at the rig's orientation, times the exposure, plus shot and read noise (deterministic seed), clipped,
// through a response curve and quantised to 8 bits.
#include "capture/rig_source.h"
#include "source/source_spec.h"

#include <functional>
#include <string>
#include <vector>

namespace glint::capture {

// Linear signal in [0, 1] -> encoded [0, 1]. "srgb", "gamma:G" (signal^(1/G)) or "film" (an S-curve no power
// law fits, to exercise calibration).
Result<std::function<double(double)>> simulatedResponse(const std::string& name);

enum class RigPath { Still, Turn, Sway };

struct VirtualRigSettings {
    std::string probePath;
    int width = 160;
    int height = 120;
    double frontFovDegrees = camera::kDefaultFrontFovDegrees;
    double backFovDegrees = camera::kDefaultBackFovDegrees;
    int frontExposures = 2;            // seed: short + long
    int backExposures = 1;             // seed: one
    double bracketStops = 4.0;         // the shortest exposure is 2^-stops of the longest
    double longExposureSeconds = 0.0;  // 0: auto, the probe's log-average luminance at 18%
    std::string response = "srgb";
    double readNoise = 0.002;          // full-scale units
    double fullWellElectrons = 20000;  // shot noise; 0 turns it off
    unsigned seed = 1;
    RigPath path = RigPath::Still;
    double startSeconds = 0.0;
    double intervalSeconds = 1.0 / 30.0;  // simulated time between grabs
    double turnDegreesPerSecond = 30.0;
    int supersample = 2;                  // rays per pixel side
};

class VirtualRig final : public RigSource {
public:
    static Result<std::unique_ptr<VirtualRig>> open(const VirtualRigSettings& settings, std::string description = {});
    // From "virtual:PROBE?..." (keys in docs/capture.md).
    static Result<std::unique_ptr<VirtualRig>> open(const SourceSpec& spec);

    Result<camera::RigFrames> grab() override;
    std::string describe() const override { return description_; }
    const camera::RigDescription& rig() const override { return rig_; }

    // The device orientation the path gives at simulated time t. The camera sees, in device direction d, the
    // probe's direction R^-1 d, which is what Orientation::lookupRotation assumes (d_map = R0 R^-1 d).
    Orientation orientationAt(double seconds) const;
    // The exposure times of one camera's bracket, shortest first.
    std::vector<double> exposureSeconds(camera::CameraFacing facing) const;
    // The noise-free radiance a camera's pixel sees at orientation R (the ground truth for tests).
    RadianceImage trueRadiance(camera::CameraFacing facing, const Orientation& orientation) const;

private:
    VirtualRig() = default;
    camera::RawFrame expose(const RadianceImage& radiance, double seconds, std::uint64_t streamSeed) const;

    VirtualRigSettings settings_;
    std::string description_;
    camera::RigDescription rig_;
    RadianceImage probe_;
    std::function<double(double)> encode_;
    double longSeconds_ = 0.0;
    std::uint64_t grabs_ = 0;
};

}  // namespace glint::capture
