#pragma once
// Camera frames an application captured itself (its own camera API, a platform that Glint does not drive), for
// Lighting::submitCameraFrames: the exposure bracket of the front camera and of the back camera, which Glint
// merges into pseudo-HDR radiance and stitches into the environment as its own camera sources do
// (docs/capture.md).
#include <glint/Orientation.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace glint {

enum class CameraPixelFormat { Rgb24, Bgr24, Yuyv, Nv12, Mjpeg };

// One exposure of one camera. The bytes are borrowed for the call only.
struct CameraExposure {
    CameraPixelFormat format = CameraPixelFormat::Rgb24;
    int width = 0;
    int height = 0;
    int strideBytes = 0;  // bytes per row (of the luma plane for NV12); 0: tightly packed
    const std::uint8_t* bytes = nullptr;
    std::size_t byteCount = 0;
    double exposureSeconds = 0.0;  // as the sensor reports it
    double analogueGain = 1.0;
    bool yuvFullRange = false;  // YUYV / NV12: full-range (JPEG) BT.601 instead of limited range
};

struct CameraFrames {
    std::vector<CameraExposure> front;  // the user-facing camera, one or more exposures (the seed: short and long)
    std::vector<CameraExposure> back;   // the camera facing away from the user; empty on a one-camera device
    double frontFovDegrees = 56.0;      // horizontal fields of view
    double backFovDegrees = 75.0;
    Orientation capturedAt;             // the device orientation while the frames were taken
};

}  // namespace glint
