#pragma once
// Recovering a camera's response curve from a bracket of a static scene (Debevec & Malik 1997, "Recovering High
// Dynamic Range Radiance Maps from Photographs", section 2.1 and its appendix).
#include "camera/response.h"

#include <glint/Result.h>

#include <span>

namespace glint::camera {

struct CalibrationExposure {
    ImageView<const Rgba8> frame;
    double exposureSeconds = 0.0;
};

struct CalibrationSettings {
    int samples = 200;       // pixels used per channel, chosen to spread over the codes of the middle exposure
    double smoothness = 20;  // lambda of the second-difference term
};

// Solves per channel for g(Z) = ln f^-1(Z) and ln E_i minimising
//   sum_ij [w(Z_ij) (g(Z_ij) - ln E_i - ln t_j)]^2 + lambda sum_z [w(z) g''(z)]^2,  g(128) = 0,
// with the hat weight w(z) = min(z, 255 - z) + 1 (the +1 keeps the ends in the smoothness term), by least
// squares (cv::solve, QR). The result is made non-decreasing, exponentiated and normalised (code 255 -> 1).
// Needs at least two exposures of one size with distinct, finite, positive times.
Result<InverseResponse> calibrateResponse(std::span<const CalibrationExposure> bracket, const CalibrationSettings& settings = {});

}  // namespace glint::camera
