#pragma once
// The contract between whatever delivers environments (capture's camera sources, scene's still images) and what
// consumes them (scene's Lighting and LiveEnvironment): one captured environment and the source that captures it.
// Every source delivers an equirect radiance image in the device frame it was captured at.
#include <glint/Image.h>
#include <glint/Orientation.h>
#include <glint/Result.h>

#include <cstdint>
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

}  // namespace glint
