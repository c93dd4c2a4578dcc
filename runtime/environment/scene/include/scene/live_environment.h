#pragma once
// A live environment: capture + stitch (the source's capture()) and Lighting::submit on worker threads, so the
// render thread only ever reads Lighting::maps(). Frames that arrive while a bake is running wait in a one-slot
// mailbox; a newer one replaces them (newest wins) and the replaced one is counted as dropped.
// Failures keep the last good environment: the first failure of a streak is logged once, captures are retried
// with exponential back-off, and the recovery is logged once. A capture that takes longer than the stall
// timeout is reported once as a stall; rendering goes on regardless.
#include "scene/environment_source.h"

#include <glint/Lighting.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace glint {

struct LiveEnvironmentSettings {
    std::chrono::milliseconds captureInterval{0};  // least time between the starts of two captures
    std::chrono::milliseconds retryInitial{50};    // back-off after the first failure, doubling each time
    std::chrono::milliseconds retryMax{2000};
    std::chrono::milliseconds stallTimeout{1000};
    std::function<void(const std::string&)> log;   // one line per event; default: stderr
};

struct LiveEnvironmentStats {
    std::uint64_t captured = 0;        // successful captures
    std::uint64_t submitted = 0;       // environments handed to the sink (Lighting::submit)
    std::uint64_t dropped = 0;         // captures replaced in the mailbox by a newer one before being submitted
    std::uint64_t failedCaptures = 0;  // errors from the source, and captures rejected for non-finite radiance
    std::uint64_t recoveries = 0;      // failure streaks that ended with a good capture
    std::uint64_t stalls = 0;          // captures that overran the stall timeout
    std::uint64_t lastSubmittedSequence = 0;
    bool failing = false;
    bool stalled = false;
    std::string lastError;
};

class LiveEnvironment {
public:
    using Sink = std::function<void(const EnvironmentCapture&)>;

    // Starts the worker threads at once.
    LiveEnvironment(std::unique_ptr<EnvironmentSource> source, Lighting& lighting, LiveEnvironmentSettings settings = {});
    LiveEnvironment(std::unique_ptr<EnvironmentSource> source, Sink sink, LiveEnvironmentSettings settings = {});
    ~LiveEnvironment();
    LiveEnvironment(const LiveEnvironment&) = delete;
    LiveEnvironment& operator=(const LiveEnvironment&) = delete;

    // Ends both threads; waits for a capture in progress (sources bound their own blocking).
    void stop();
    LiveEnvironmentStats stats() const;
    // Waits until `done(stats)` holds or the timeout passes; for tools and tests, never for the render thread.
    bool waitFor(const std::function<bool(const LiveEnvironmentStats&)>& done, std::chrono::milliseconds timeout) const;

private:
    void captureLoop();
    void submitLoop();
    void log(const std::string& line) const;
    bool sleepFor(std::chrono::milliseconds duration);  // false when stopping

    std::unique_ptr<EnvironmentSource> source_;
    Sink sink_;
    LiveEnvironmentSettings settings_;
    std::string description_;

    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    bool stopping_ = false;
    std::optional<EnvironmentCapture> mailbox_;
    bool capturing_ = false;
    std::chrono::steady_clock::time_point captureStarted_;
    LiveEnvironmentStats stats_;
    std::thread captureThread_;
    std::thread submitThread_;
};

// Non-finite or negative radiance is not an environment: the first bad texel, or nothing.
std::optional<std::string> findInvalidRadiance(RadianceView equirect);

}  // namespace glint
