#pragma once
// Where an environment comes from, named by a source string shared by <lighting source="..."> and --env
// (docs/capture.md lists them):
//   default                  the built-in studio
//   area-light               the studio's key light alone in the dark (one conventional area light)
//   PATH.hdr|.exr|.png|.jpg  an equirect image file
//   virtual:PROBE.hdr[?...]  a simulated dual-camera rig looking into an HDR probe
//   frames:DIR[?...]         a recorded frame set (manifest.yml + PNG frames)
//   video:FILE[,BACK][?...]  video files through OpenCV
//   v4l2:/dev/videoN[,...]   V4L2 devices through OpenCV
//   libcamera[:ID[,ID]]      cameras through libcamera (GLINT_WITH_LIBCAMERA)
// Every source delivers an equirect radiance image in the device frame it was captured at.
#include <glint/Image.h>
#include <glint/Orientation.h>
#include <glint/Result.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glint {

struct EnvironmentCapture {
    RadianceImage equirect;  // CONVENTIONS.md equirect layout, linear radiance
    Orientation capturedAt;  // R0 of the device when the frames were taken
    double timestampSeconds = 0.0;
    std::uint64_t sequence = 0;  // increases by one per capture of a live source
    std::vector<Rgba8Image> cameraInputs;  // reduced copies of the camera frames (EnvironmentMaps::cameraInputs)
};

class EnvironmentSource {
public:
    virtual ~EnvironmentSource() = default;
    // One environment. A live source blocks at most for its own timeout (a stalled camera is an error, not a hang).
    virtual Result<EnvironmentCapture> capture() = 0;
    // The source string it was opened from and what it is, for messages.
    virtual std::string describe() const = 0;
    // False for sources that never change (the studio, an image file): no need to capture them again.
    virtual bool live() const { return false; }
};

Result<std::unique_ptr<EnvironmentSource>> openEnvironmentSource(const std::string& sourceSpec);

// Opens the source and captures once: the environment a source string names right now.
Result<RadianceImage> readEnvironment(const std::string& sourceSpec);

}  // namespace glint
