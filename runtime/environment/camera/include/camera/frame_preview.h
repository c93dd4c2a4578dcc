#pragma once
// Reduced copies of an update's camera frames, for inspectors (EnvironmentMaps::cameraInputs): each exposure
// decoded only at a grid of its pixels, so a preview costs a small fraction of the update.
#include "camera/camera_pipeline.h"

#include <glint/Image.h>

#include <vector>

namespace glint::camera {

// Front exposures, then back ones, each at most `maxWidth` pixels wide (point samples). A frame that does not
// decode is left out: the update itself reports it.
std::vector<Rgba8Image> previewFrames(const RigFrames& frames, int maxWidth = 160);

}  // namespace glint::camera
