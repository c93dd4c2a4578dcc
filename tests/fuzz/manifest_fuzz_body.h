#pragma once
// One fuzz input through the reader of a recorded frame set's manifest (manifest.yml). Besides crashes and
// sanitizer reports it checks that a manifest either fails with an error naming its file or describes a set the
// camera pipeline can replay: a front camera, captures that each list frames with a file, a positive, finite
// exposure and gain, and a unit orientation.
// Shared by the libFuzzer target (manifest_fuzz.cpp) and the test that replays kept inputs.
#include "tests/fuzz/fuzz_check.h"

#include "capture/frame_manifest.h"

#include <cmath>
#include <string>

namespace glint::fuzz {

inline void fuzzManifestOnce(const std::string& text) {
    const Result<capture::FrameManifest> manifest = capture::parseFrameManifest(text, "fuzz.yml");
    if (!manifest) {
        check(manifest.error().find("'fuzz.yml'") != std::string::npos, "the error names the file");
        return;
    }
    check(manifest.value().rig.front.width() >= 2 && manifest.value().rig.front.height() >= 2, "a front camera");
    check(!manifest.value().captures.empty(), "at least one capture");
    for (const capture::ManifestCapture& capture : manifest.value().captures) {
        check(!capture.frames.empty(), "every capture lists frames");
        check(std::isfinite(capture.timestamp), "a finite timestamp");
        const glm::quat q = capture.orientation.deviceToWorld();
        check(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z), "a finite orientation");
        check(std::abs(glm::length(q) - 1.0f) < 1e-3f, "a unit orientation");
        for (const capture::ManifestFrame& frame : capture.frames) {
            check(!frame.file.empty(), "every frame names its file");
            check(std::isfinite(frame.exposureSeconds) && frame.exposureSeconds > 0.0, "a positive, finite exposure");
            check(std::isfinite(frame.gain) && frame.gain > 0.0, "a positive, finite gain");
        }
    }
}

}  // namespace glint::fuzz
