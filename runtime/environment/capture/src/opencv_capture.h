#pragma once
// video:FILE[,BACK] and v4l2:/dev/videoN[,/dev/videoM] through OpenCV's VideoCapture.
// A video file holds one exposure per frame (exposure=SECONDS, default 1, sets its relative time). A V4L2 device
// is switched to manual exposure and cycled through the bracket with CAP_PROP_EXPOSURE (V4L2 exposure_absolute,
// 100 us units), dropping `settle` frames after each change; where the driver refuses manual exposure the camera
// delivers one auto-exposed frame per grab and describe() says so.
#include "capture/rig_source.h"
#include "source/source_spec.h"

#include <memory>
#include <string>

namespace glint::capture {

Result<std::unique_ptr<RigSource>> openOpenCvRig(const SourceSpec& spec);

}  // namespace glint::capture
