#pragma once
// frames:DIR: a recorded set of camera frames. DIR holds 8-bit PNG frames and manifest.yml (cv::FileStorage YAML):
//   glint_frames: 1
//   source: the source string it was recorded from
//   response_profile: a camera profile beside the manifest (optional; how to linearise these frames)
//   cameras: [ { facing: front|back, width, height, fx, fy, cx, cy } ... ]
//   captures: [ { sequence, timestamp, orientation: [w, x, y, z],
//                 frames: [ { camera: front|back, exposure_seconds, gain, file } ... ] } ... ]
// docs/capture.md describes it with an example.
#include "capture/frame_manifest.h"
#include "capture/rig_source.h"
#include "source/source_spec.h"

#include <string>
#include <vector>

namespace glint::capture {

class FrameSetSource final : public RigSource {
public:
    // From "frames:DIR?loop=1" (loop=0: an error after the last capture instead of starting again).
    static Result<std::unique_ptr<FrameSetSource>> open(const SourceSpec& spec);

    Result<camera::RigFrames> grab() override;
    std::string describe() const override { return description_; }
    const camera::RigDescription& rig() const override { return manifest_.rig; }
    std::optional<std::string> responseProfile() const override { return responseProfile_; }
    std::size_t captureCount() const { return manifest_.captures.size(); }

private:
    FrameSetSource() = default;

    std::string directory_;
    std::string description_;
    FrameManifest manifest_;
    std::optional<std::string> responseProfile_;  // the manifest's profile, as a path beside it
    std::size_t next_ = 0;
    bool loop_ = true;
};

// Grabs `count` brackets from `source` and writes them to `directory` (created) with a manifest. Frames are
// decoded to 8-bit RGB first, so a set recorded from YUYV or MJPEG cameras replays as PNG. Returns the number of
// captures written; a failed grab is an error naming it, and what was written before stays valid.
Result<int> recordFrameSet(RigSource& source, const std::string& directory, int count,
                           const std::string& responseProfile = {});

}  // namespace glint::capture
