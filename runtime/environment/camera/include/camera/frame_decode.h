#pragma once
// Camera frames as a sensor or a driver delivers them, and the stage that decodes one into 8-bit RGB.
// Nothing here is linear light yet: the codes still carry the camera's response curve (see response.h).
#include <glint/Image.h>
#include <glint/Result.h>

#include <cstdint>
#include <string_view>
#include <vector>

namespace glint::camera {

// Named by the order of the bytes in memory, not by a fourcc: libcamera's RGB888 (DRM fourcc RG24) is stored
// B, G, R and is `Bgr24` here; its BGR888 is `Rgb24`. OpenCV's 8-bit colour images are `Bgr24`.
enum class PixelFormat { Rgb24, Bgr24, Yuyv, Nv12, Mjpeg };

std::string_view pixelFormatName(PixelFormat format);

// One exposure of one camera. `bytes` holds the whole frame: for NV12 the Y plane (height rows of `strideBytes`)
// followed by the interleaved CbCr plane (height / 2 rows of `strideBytes`); for MJPEG the compressed stream.
struct RawFrame {
    PixelFormat format = PixelFormat::Rgb24;
    int width = 0;
    int height = 0;
    int strideBytes = 0;  // 0: tightly packed
    std::vector<std::uint8_t> bytes;
    double exposureSeconds = 0.0;  // as the sensor reports it, gain not included
    double analogueGain = 1.0;
    double timestampSeconds = 0.0;
    bool yuvFullRange = false;  // YUYV/NV12: full-range (JPEG) BT.601 instead of limited range
};

// Bytes a frame of this format needs, for the stride it declares (MJPEG: unknown, returns 0).
std::size_t requiredFrameBytes(const RawFrame& frame);

// Decodes every stride-th pixel of the frame in x and y into a caller-owned view of the frame's size divided by
// the stride (rounded down; alpha set to 255): output pixel (i, j) is the frame's pixel (stride i + stride / 2,
// stride j + stride / 2), and stride 1 is the whole frame. An environment update reads only the grid its maps
// resolve (camera/stitch.h). A frame shorter than its format and size need, a stride smaller than a row, a size
// that does not match `out`, or an MJPEG stream OpenCV cannot decode is an error that says which; nothing is
// written past the frame's bytes. Only MJPEG allocates (in OpenCV; it decodes the whole frame).
Result<void> decodeFrame(const RawFrame& frame, ImageView<Rgba8> out, int stride = 1);

}  // namespace glint::camera
