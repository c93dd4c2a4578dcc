#pragma once
// A camera rig: something that delivers one exposure bracket per camera per grab (seed Figure 4.3: "take").
// The camera pipeline (runtime/environment/camera/) turns a grab into an environment; sources only deliver frames.
#include "camera/camera_pipeline.h"
#include "source/source_spec.h"

#include <glint/Result.h>

#include <memory>
#include <optional>
#include <string>

namespace glint::capture {

class RigSource {
public:
    virtual ~RigSource() = default;
    // One bracket per camera. Blocks at most for the source's own timeout; a camera that has gone away is an
    // error (the next grab tries to reopen it), never an exception.
    virtual Result<camera::RigFrames> grab() = 0;
    virtual std::string describe() const = 0;
    // Size and field of view of each camera, fixed once the source is open.
    virtual const camera::RigDescription& rig() const = 0;
    // The response profile the source knows its frames were written with (a recorded set's manifest names one).
    virtual std::optional<std::string> responseProfile() const { return std::nullopt; }
};

// The rig a camera source names (SourceSpec::camera()), fault plans included; the string form parses it first.
Result<std::unique_ptr<RigSource>> openRigSource(const SourceSpec& spec);
Result<std::unique_ptr<RigSource>> openRigSource(const std::string& sourceSpec);

}  // namespace glint::capture
