#pragma once
// A rig wrapper that injects the faults a live camera shows, on a schedule: the runtime must keep rendering
// with the last good environment, log once, retry with back-off and recover (scene/live_environment.h).
#include "capture/rig_source.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

namespace glint::capture {

enum class FaultKind {
    Disconnect,  // grab fails: the camera has gone away
    Stall,       // grab blocks for `stall`, then delivers a late frame
    ShortFrame,  // the front camera's first frame loses the second half of its bytes
    WrongSize,   // the front camera's first frame arrives at half the configured width
    CorruptData, // the front camera's first frame claims to be MJPEG but holds raw pixels
    NonFinite,   // the front exposure time becomes NaN and the back analogue gain Inf
};
std::string_view faultKindName(FaultKind kind);

struct FaultEvent {
    FaultKind kind = FaultKind::Disconnect;
    std::uint64_t atGrab = 0;  // first grab (0-based) it affects
    std::uint64_t count = 1;   // how many grabs in a row
    std::chrono::milliseconds stall{200};
};

// "disconnect@3x2+stall@6" (grab 3 and 4 disconnected, grab 6 stalls 200 ms; "stall@6:500ms" sets the time).
Result<std::vector<FaultEvent>> parseFaultPlan(const std::string& plan);

class FaultInjectingRig final : public RigSource {
public:
    FaultInjectingRig(std::unique_ptr<RigSource> inner, std::vector<FaultEvent> plan);

    Result<camera::RigFrames> grab() override;
    std::string describe() const override { return "faults(" + inner_->describe() + ")"; }
    const camera::RigDescription& rig() const override { return inner_->rig(); }
    std::optional<std::string> responseProfile() const override { return inner_->responseProfile(); }

    // Ends a stall early (the owner is shutting down).
    void interrupt();
    std::uint64_t grabs() const;
    std::uint64_t injected() const;

private:
    std::unique_ptr<RigSource> inner_;
    std::vector<FaultEvent> plan_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    bool interrupted_ = false;
    std::uint64_t grabs_ = 0;
    std::uint64_t injected_ = 0;
};

}  // namespace glint::capture
