#pragma once
// libcamera[:FRONT_ID[,BACK_ID]][?size=WxH&bracket=2&stops=3&exposure=S&gain=G&timeout=MS]: real cameras through
// libcamera (CMake option GLINT_WITH_LIBCAMERA). Without IDs the front and back cameras are chosen by their
// Location property (the first two cameras when none has one). Each camera streams with AeEnable = false and the
// runtime sets ExposureTime and AnalogueGain per request, cycling the bracket; frames are matched to bracket
// slots by the ExposureTime the sensor reports, or by the one their own request asked for when it reports none
// (capture/bracket_slots.h). Built without libcamera, the source is an error that says so.
#include "capture/rig_source.h"
#include "source/source_spec.h"

namespace glint::capture {

Result<std::unique_ptr<RigSource>> openLibcameraRig(const SourceSpec& spec);
// Whether this build can talk to libcamera at all.
bool libcameraAvailable();

}  // namespace glint::capture
