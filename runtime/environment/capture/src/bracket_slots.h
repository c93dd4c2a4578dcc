#pragma once
// The exposure bracket of a camera that streams with manual exposure (libcamera_rig.cpp), kept apart from the camera
// so that it can be tested without one. Each request queued is given the next exposure of the bracket, and
// remembers it until it completes; each completed request's frame is filed under the slot of the exposure the
// sensor reports, or of the one that request asked for when the sensor reports none (vimc). Requests complete in
// whatever order the camera finishes them, and several are in flight at once, so what the last queued request
// asked for says nothing about the one that completed.
#include "camera/frame_decode.h"

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace glint::capture {

class BracketSlots {
public:
    // Exposure times in seconds, one per slot, all positive.
    explicit BracketSlots(std::vector<double> exposureSeconds);

    // The exposure the request `request` (a key unique among the requests in flight) is to ask for: the bracket's
    // exposures in turn.
    double queue(std::uint64_t request);

    // Files the frame of a completed request, with the exposure the sensor reports if it reports one, and sets the
    // frame's exposureSeconds to the exposure filed. The slot is the bracket exposure nearest to that exposure
    // (controls take a few frames to apply); a frame whose exposure is a factor of 1.25 or more off every bracket
    // exposure, or of a request that was never queued, is dropped. A newer frame replaces an older one in its slot. Returns the slot filed.
    std::optional<std::size_t> complete(std::uint64_t request, camera::RawFrame frame, std::optional<double> reportedSeconds);

    // Whether every slot holds a frame filed since the last take().
    bool full() const;
    // The frames, in bracket order, leaving the slots empty. Only when full().
    std::vector<camera::RawFrame> take();

private:
    std::vector<double> exposureSeconds_;
    std::size_t nextExposure_ = 0;
    std::map<std::uint64_t, double> requested_;  // the exposure each request in flight asked for
    std::vector<std::optional<camera::RawFrame>> slots_;
};

}  // namespace glint::capture
