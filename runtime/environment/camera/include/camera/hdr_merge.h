#pragma once
// Pseudo-HDR from a few exposures of one camera (seed section 4.4) and the radiance scale of CONVENTIONS.md.
#include "camera/response.h"

#include <glint/Image.h>
#include <glint/Result.h>

#include <cstddef>
#include <span>

namespace glint::camera {

inline constexpr int kMaxExposures = 8;

struct Exposure {
    ImageView<const Rgba8> frame;  // codes as the camera wrote them
    double exposureSeconds = 0.0;  // effective: exposure time times analogue gain
};

struct MergeSettings {
    // A pixel of any exposure but the shortest is rejected when one of its channels reaches this code: it is
    // (close to) over-exposed and its colour is not credible (seed 4.4: "overexposed pixels in the image with a
    // long exposure time are not credible and the values from the other image will be used").
    int clipCode = 250;
};

struct MergeStats {
    std::size_t pixels = 0;
    std::size_t rejectedOverExposed = 0;  // exposure pixels dropped by the rejection test
    std::size_t overExposedInAll = 0;     // pixels clipped even in the shortest exposure: a lower bound only
};

// Merge stage. Each channel is E = sum_i w_i f^-1(Z_i) / t_i / sum_i w_i with w_i = h(Z_i) t_i, the hat weight
// h(Z) = min(Z, 255 - Z) (Debevec & Malik 1997) times the exposure time (dividing by t_i amplifies an exposure's
// noise by 1/t_i; without the factor a short exposure's dark codes biased a noisy ramp by 16%), rejected pixels 0. Where every weight is 0 (a
// channel black or white in every exposure) the shortest exposure's value is used if its code is bright, the
// longest's if it is dark. Output is radiance in response units per second. N = 1 is linearise / t.
// The exposures must have one size, equal to `out`'s, and finite positive times; otherwise an error names which.
Result<MergeStats> mergeExposures(std::span<const Exposure> exposures, const InverseResponse& response,
                                  const MergeSettings& settings, MutableRadianceView out);

// The radiance scale (CONVENTIONS.md): after the merge, `wellExposedWhite` (1.0) is the brightest well-exposed
// value and values above it are compressed so that the range reaches `ceiling` (1.5), the seed's "upper part
// simulates overexposure". `Keep` skips the compression for physically based use.
struct RadianceScale {
    enum class Highlights { Compress, Clip, Keep };
    float wellExposedWhite = 1.0f;
    float ceiling = 1.5f;
    Highlights highlights = Highlights::Compress;
};

// The brightest well-exposed radiance of a rig: the largest value the longest exposure still records without
// rejection, f^-1(clipCode - 1) / t_longest (largest channel). It depends on the exposure settings only, not on
// the scene, so the scale does not flicker from frame to frame and both cameras share it.
float brightestWellExposed(double longestExposureSeconds, const InverseResponse& response, const MergeSettings& settings);

// Scale stage, in place: x -> s x with s = wellExposedWhite / brightest, then the highlight mapping above
// (Compress: white + (ceiling - white)(1 - exp(-(x - white) / (ceiling - white))), C1 at white).
void scaleRadiance(std::span<glm::vec3> values, float brightest, const RadianceScale& scale);
float scaleValue(float radiance, float brightest, const RadianceScale& scale);

}  // namespace glint::camera
