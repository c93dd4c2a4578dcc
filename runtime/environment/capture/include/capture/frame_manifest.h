#pragma once
// The manifest of a recorded frame set (manifest.yml; frame_set.h shows its layout), read from its text so that
// the set's directory is needed only for the frames themselves.
#include "camera/camera_pipeline.h"

#include <glint/Orientation.h>
#include <glint/Result.h>

#include <cstdint>
#include <string>
#include <vector>

namespace glint::capture {

struct ManifestFrame {
    camera::CameraFacing camera;
    double exposureSeconds;
    double gain;
    std::string file;  // relative to the set's directory
};

struct ManifestCapture {
    std::uint64_t sequence;
    double timestamp;
    Orientation orientation;
    std::vector<ManifestFrame> frames;
};

struct FrameManifest {
    camera::RigDescription rig;
    std::string responseProfile;  // relative to the set's directory; empty when the manifest names none
    std::vector<ManifestCapture> captures;
};

// `name` stands for the file in errors, which say "manifest 'NAME': " and what is wrong.
Result<FrameManifest> parseFrameManifest(const std::string& text, const std::string& name);

}  // namespace glint::capture
