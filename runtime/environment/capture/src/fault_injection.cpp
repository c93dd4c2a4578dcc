#include "fault_injection.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace glint::capture {

std::string_view faultKindName(FaultKind kind) {
    switch (kind) {
        case FaultKind::Disconnect: return "disconnect";
        case FaultKind::Stall: return "stall";
        case FaultKind::ShortFrame: return "short";
        case FaultKind::WrongSize: return "size";
        case FaultKind::CorruptData: return "corrupt";
        case FaultKind::NonFinite: return "nan";
    }
    return "unknown";
}

Result<std::vector<FaultEvent>> parseFaultPlan(const std::string& plan) {
    std::vector<FaultEvent> events;
    std::stringstream stream(plan);
    std::string item;
    while (std::getline(stream, item, '+')) {
        const std::size_t at = item.find('@');
        if (at == std::string::npos) return Error{"fault '" + item + "' is not KIND@GRAB[xCOUNT][:MSms]"};
        FaultEvent event;
        const std::string kind = item.substr(0, at);
        bool known = false;
        for (FaultKind candidate : {FaultKind::Disconnect, FaultKind::Stall, FaultKind::ShortFrame, FaultKind::WrongSize,
                                    FaultKind::CorruptData, FaultKind::NonFinite}) {
            if (kind == faultKindName(candidate)) event.kind = candidate, known = true;
        }
        if (!known) return Error{"fault kind '" + kind + "' is not disconnect, stall, short, size, corrupt or nan"};
        char* end = nullptr;
        const char* text = item.c_str() + at + 1;
        event.atGrab = std::strtoull(text, &end, 10);
        if (end == text) return Error{"fault '" + item + "': no grab number"};
        if (*end == 'x') {
            text = end + 1;
            event.count = std::strtoull(text, &end, 10);
            if (end == text || event.count == 0) return Error{"fault '" + item + "': bad count"};
        }
        if (*end == ':') {
            text = end + 1;
            const long ms = std::strtol(text, &end, 10);
            if (end == text || ms < 0 || std::string(end) != "ms") return Error{"fault '" + item + "': stall time must be Nms"};
            event.stall = std::chrono::milliseconds(ms);
        }
        if (*end != '\0') return Error{"fault '" + item + "' has trailing text"};
        events.push_back(event);
    }
    if (events.empty()) return Error{"empty fault plan"};
    return events;
}

FaultInjectingRig::FaultInjectingRig(std::unique_ptr<RigSource> inner, std::vector<FaultEvent> plan)
    : inner_(std::move(inner)), plan_(std::move(plan)) {}

void FaultInjectingRig::interrupt() {
    std::lock_guard lock(mutex_);
    interrupted_ = true;
    wake_.notify_all();
}

std::uint64_t FaultInjectingRig::grabs() const {
    std::lock_guard lock(mutex_);
    return grabs_;
}

std::uint64_t FaultInjectingRig::injected() const {
    std::lock_guard lock(mutex_);
    return injected_;
}

Result<camera::RigFrames> FaultInjectingRig::grab() {
    std::uint64_t index;
    const FaultEvent* active = nullptr;
    {
        std::lock_guard lock(mutex_);
        index = grabs_++;
        for (const FaultEvent& event : plan_) {
            if (index >= event.atGrab && index < event.atGrab + event.count) active = &event;
        }
        if (active) ++injected_;
    }
    if (!active) return inner_->grab();
    switch (active->kind) {
        case FaultKind::Disconnect: return Error{"camera disconnected (injected at grab " + std::to_string(index) + ")"};
        case FaultKind::Stall: {
            std::unique_lock lock(mutex_);
            wake_.wait_for(lock, active->stall, [&] { return interrupted_; });
            break;
        }
        default: break;
    }
    Result<camera::RigFrames> grabbed = inner_->grab();
    if (!grabbed || grabbed.value().front.empty()) return grabbed;
    camera::RigFrames frames = std::move(grabbed.value());
    camera::RawFrame& first = frames.front.front();
    switch (active->kind) {
        case FaultKind::ShortFrame: first.bytes.resize(first.bytes.size() / 2); break;
        case FaultKind::WrongSize: {
            // A consistent frame of another size: half the width, every other pixel.
            const int bytesPerPixel = first.width > 0 ? static_cast<int>(first.bytes.size() / (static_cast<std::size_t>(first.width) * first.height)) : 3;
            const int width = first.width / 2;
            std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width) * first.height * bytesPerPixel);
            for (int y = 0; y < first.height; ++y)
                for (int x = 0; x < width; ++x)
                    for (int b = 0; b < bytesPerPixel; ++b)
                        bytes[(static_cast<std::size_t>(y) * width + x) * bytesPerPixel + b] =
                            first.bytes[(static_cast<std::size_t>(y) * first.width + 2 * x) * bytesPerPixel + b];
            first.width = width;
            first.strideBytes = 0;
            first.bytes = std::move(bytes);
            break;
        }
        case FaultKind::CorruptData: first.format = camera::PixelFormat::Mjpeg; break;
        case FaultKind::NonFinite:
            first.exposureSeconds = std::numeric_limits<double>::quiet_NaN();
            if (!frames.back.empty()) frames.back.front().analogueGain = std::numeric_limits<double>::infinity();
            break;
        default: break;
    }
    return frames;
}

}  // namespace glint::capture
