#pragma once
// Stitch stage: the front and back cameras' radiance -> the dual-hemisphere map (seed section 4.1) and the
// equirect map that Lighting::submit takes. Tables are built once per configuration: per output texel and camera
// one tap and its bilinear footprint on the camera's grid (every stride-th pixel, StitchSettings). The pipeline
// merges exposures at the grid's pixels only; a stitch is four reads per tap.
#include "camera/camera_model.h"

#include <glint/Image.h>
#include <glint/Result.h>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace glint::camera {

// What fills the parts of a hemisphere the camera does not see.
//  stretch: the seed's method: the whole camera image is stretched over its half of the dual map (the half's
//           u, v index the image directly), so the camera's 56 or 75 degrees cover the hemisphere and beyond.
//           Angles are wrong everywhere but the centre; nothing is left empty.
//  mirror:  exact pinhole projection inside the field of view; outside, the angle from the optical axis is
//           reflected at the image border along the same radial line (a mirrored extension), so the fill continues
//           the border's content without a seam.
//  blur:    exact inside; outside, the border pixel on the same radial line fades within 8 degrees into a blurred
//           copy of the image (8 x 6 box) read there, which fades within 60 degrees beyond the border into the
//           image's mean colour: the dominant colour of each side without repeating detail.
enum class FillMethod { Stretch, Mirror, Blur };
Result<FillMethod> parseFillMethod(std::string_view name);
std::string_view fillMethodName(FillMethod method);

struct StitchSettings {
    CameraModel front;
    std::optional<CameraModel> back;  // none: the back hemisphere takes the front camera's mean colour
    int dualHeight = 128;             // dual map is 2H x H; 0: no dual map (only the equirect one is stitched)
    int equirectWidth = 256;          // equirect map is W x W/2
    FillMethod fill = FillMethod::Mirror;
    float blendHalfWidth = 0.1f;      // seed eq. 4.2
    // Each camera is read on a grid of every stride-th pixel in x and y, grid pixel (i, j) being the frame's pixel
    // (s i + s/2, s j + s/2); the stride must divide the frame's width and height. Taps keep the camera's exact
    // geometry (the fills fold at the frame's own border) and interpolate between the grid's pixels. 1 reads the
    // frame at full resolution; samplingStride picks the coarsest grid the maps still resolve.
    int frontStride = 1;
    int backStride = 1;
};

// The largest stride dividing the camera's width and height whose grid pitch at the image centre (the coarsest
// place of a pinhole image) is at most half the finest texel of a W x W/2 equirect map and a 2H x H dual map:
// 2 pi / W and, at the centre of a half, 2 sqrt(2) / H radians. The grid still samples twice per texel what the
// maps can hold, and an update decodes and merges about a stride^2-th of the frame. 1 when no coarser grid does.
// A dualHeight of 0 leaves the dual map out.
int samplingStride(const CameraModel& camera, int equirectWidth, int dualHeight);

// How an output texel reads one camera: a bilinear tap at continuous pixel (x, y); `fill` of it is replaced by
// the blurred image at the same place, and `mean` of that by the image's mean colour (blur fill only).
struct CameraTap {
    float x = 0.0f;
    float y = 0.0f;
    float fill = 0.0f;
    float mean = 0.0f;
};

// The tap for a device-frame direction, in the frame's pixel coordinates; exposed so that tests can pin each
// fill's geometry.
CameraTap cameraTap(const CameraModel& camera, FillMethod fill, glm::vec3 deviceDirection);

// The pixels of a camera the stitch reads: every stride-th pixel of the frame in x and y, grid pixel (i, j) being
// the frame's pixel (stride i + stride / 2, stride j + stride / 2).
struct CameraGrid {
    int stride = 1;
    int width = 0;
    int height = 0;
    static CameraGrid of(const CameraModel& camera, int stride);
};

// Radiance of one camera at the pixels of its grid (Stitcher::grid), row-major.
using CameraSamples = const glm::vec3*;

class Stitcher {
public:
    static Result<Stitcher> build(const StitchSettings& settings);

    // The grid the stitch reads from a camera (StitchSettings' stride); the pipeline decodes and merges it whole.
    const CameraGrid& grid(CameraFacing facing) const;

    // From the samples of each camera (`back` null when the rig has none).
    void stitchDual(CameraSamples front, CameraSamples back, MutableRadianceView dual);
    void stitchEquirect(CameraSamples front, CameraSamples back, MutableRadianceView equirect);
    // Both maps from the same samples (either may be empty): the cameras' summaries for the blur fill and a
    // missing back camera (mean, 8 x 6 box means) are computed once for the two.
    void stitch(CameraSamples front, CameraSamples back, MutableRadianceView equirect, MutableRadianceView dual);
    // From whole radiance images at the cameras' sizes (`back` empty when the rig has none). The views must match
    // the configured sizes; otherwise nothing is written and the error says which.
    Result<void> stitchDual(RadianceView front, RadianceView back, MutableRadianceView dual);
    Result<void> stitchEquirect(RadianceView front, RadianceView back, MutableRadianceView equirect);

    const StitchSettings& settings() const { return settings_; }

private:
    // A tap's bilinear footprint on its camera's grid: grid pixels base, base + 1, base + width, base + width + 1,
    // blended by tx across and ty down.
    struct Footprint {
        std::uint32_t base = 0;
        float tx = 0.0f;
        float ty = 0.0f;
    };
    struct CameraState {
        CameraGrid grid;
        RadianceImage blurred;  // 8 x 6 box-filtered copy (blur fill)
        glm::vec3 mean{0.0f};
        RadianceImage gathered;  // the grid's samples picked from a whole image
    };
    static Footprint footprint(const CameraGrid& grid, const CameraTap& tap);
    void prepare(CameraSamples front, CameraSamples back);
    Result<void> gather(RadianceView front, RadianceView back);
    // The blur fill's share of a tap whose bilinear read is `value`.
    glm::vec3 blurFill(const CameraState& state, const CameraTap& tap, glm::vec3 value) const;
    struct Loops;

    StitchSettings settings_;
    std::vector<CameraTap> dualTaps_;       // 2H x H, left half front taps, right half back taps, on the grids
    std::vector<Footprint> dualFootprints_;
    std::vector<CameraTap> equirectFront_;  // W x W/2
    std::vector<CameraTap> equirectBack_;
    std::vector<Footprint> equirectFrontFootprints_;
    std::vector<Footprint> equirectBackFootprints_;
    std::vector<float> equirectFrontWeight_;
    CameraState front_;
    CameraState back_;
};

// Bilinear read of a camera image at a continuous pixel position, clamped at the edges.
glm::vec3 samplePixel(RadianceView image, float x, float y);

}  // namespace glint::camera
