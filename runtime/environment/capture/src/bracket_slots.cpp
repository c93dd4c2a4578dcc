#include "bracket_slots.h"

#include <algorithm>
#include <cmath>

namespace glint::capture {

BracketSlots::BracketSlots(std::vector<double> exposureSeconds)
    : exposureSeconds_(std::move(exposureSeconds)), slots_(exposureSeconds_.size()) {}

double BracketSlots::queue(std::uint64_t request) {
    const double seconds = exposureSeconds_[nextExposure_];
    nextExposure_ = (nextExposure_ + 1) % exposureSeconds_.size();
    requested_[request] = seconds;
    return seconds;
}

std::optional<std::size_t> BracketSlots::complete(std::uint64_t request, camera::RawFrame frame,
                                                  std::optional<double> reportedSeconds) {
    const auto requested = requested_.find(request);
    if (requested == requested_.end()) return std::nullopt;
    const double seconds = reportedSeconds.value_or(requested->second);
    requested_.erase(requested);
    std::size_t slot = 0;
    double nearest = 1e300;
    for (std::size_t s = 0; s < exposureSeconds_.size(); ++s) {
        const double distance = std::abs(std::log(std::max(seconds, 1e-9) / exposureSeconds_[s]));
        if (distance < nearest) nearest = distance, slot = s;
    }
    if (nearest >= std::log(1.25)) return std::nullopt;
    frame.exposureSeconds = seconds;
    slots_[slot] = std::move(frame);
    return slot;
}

bool BracketSlots::full() const {
    return std::all_of(slots_.begin(), slots_.end(), [](const auto& slot) { return slot.has_value(); });
}

std::vector<camera::RawFrame> BracketSlots::take() {
    std::vector<camera::RawFrame> frames;
    for (std::optional<camera::RawFrame>& slot : slots_) {
        frames.push_back(std::move(*slot));
        slot.reset();
    }
    return frames;
}

}  // namespace glint::capture
