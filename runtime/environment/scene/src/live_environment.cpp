#include "scene/live_environment.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace glint {

std::optional<std::string> findInvalidRadiance(RadianceView equirect) {
    if (equirect.empty()) return std::string("empty environment");
    for (int y = 0; y < equirect.height(); ++y) {
        const glm::vec3* row = equirect.row(y);
        for (int x = 0; x < equirect.width(); ++x) {
            const glm::vec3 v = row[x];
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || v.x < 0.0f || v.y < 0.0f || v.z < 0.0f) {
                return "invalid radiance (" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) +
                       ") at texel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
            }
        }
    }
    return std::nullopt;
}

LiveEnvironment::LiveEnvironment(std::unique_ptr<EnvironmentSource> source, Lighting& lighting, LiveEnvironmentSettings settings)
    : LiveEnvironment(std::move(source), Sink([&lighting](const EnvironmentCapture& capture) {
                          lighting.submit(capture.equirect.view(), capture.capturedAt, capture.cameraInputs);
                      }),
                      std::move(settings)) {}

LiveEnvironment::LiveEnvironment(std::unique_ptr<EnvironmentSource> source, Sink sink, LiveEnvironmentSettings settings)
    : source_(std::move(source)), sink_(std::move(sink)), settings_(std::move(settings)), description_(source_->describe()) {
    captureThread_ = std::thread([this] { captureLoop(); });
    submitThread_ = std::thread([this] { submitLoop(); });
}

LiveEnvironment::~LiveEnvironment() { stop(); }

void LiveEnvironment::stop() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    if (captureThread_.joinable()) captureThread_.join();
    if (submitThread_.joinable()) submitThread_.join();
}

LiveEnvironmentStats LiveEnvironment::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

bool LiveEnvironment::waitFor(const std::function<bool(const LiveEnvironmentStats&)>& done, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(stats_); });
}

void LiveEnvironment::log(const std::string& line) const {
    if (settings_.log) settings_.log(line);
    else std::fprintf(stderr, "glint: %s\n", line.c_str());
}

bool LiveEnvironment::sleepFor(std::chrono::milliseconds duration) {
    std::unique_lock lock(mutex_);
    return !changed_.wait_for(lock, duration, [&] { return stopping_; });
}

void LiveEnvironment::captureLoop() {
    std::chrono::milliseconds backoff = settings_.retryInitial;
    auto streakStarted = std::chrono::steady_clock::now();
    for (;;) {
        const auto started = std::chrono::steady_clock::now();
        {
            std::lock_guard lock(mutex_);
            if (stopping_) return;
            capturing_ = true;
            captureStarted_ = started;
        }
        Result<EnvironmentCapture> captured = source_->capture();
        std::optional<std::string> error;
        if (!captured) error = captured.error();
        else if (std::optional<std::string> invalid = findInvalidRadiance(captured.value().equirect.view())) error = *invalid;

        std::vector<std::string> lines;
        {
            std::lock_guard lock(mutex_);
            capturing_ = false;
            if (stats_.stalled) {
                stats_.stalled = false;
                const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                lines.push_back("environment source '" + description_ + "' answered again after " + std::to_string(seconds) + " s");
            }
            if (error) {
                ++stats_.failedCaptures;
                stats_.lastError = *error;
                if (!stats_.failing) {
                    stats_.failing = true;
                    streakStarted = started;
                    lines.push_back("environment source '" + description_ + "' failed: " + *error +
                                    "; keeping the last good environment and retrying (back-off " +
                                    std::to_string(settings_.retryInitial.count()) + " ms doubling to " +
                                    std::to_string(settings_.retryMax.count()) + " ms)");
                }
            } else {
                if (stats_.failing) {
                    stats_.failing = false;
                    ++stats_.recoveries;
                    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - streakStarted).count();
                    lines.push_back("environment source '" + description_ + "' recovered after " + std::to_string(seconds) +
                                    " s (last error: " + stats_.lastError + ")");
                }
                ++stats_.captured;
                if (mailbox_) ++stats_.dropped;  // newest wins
                mailbox_ = std::move(captured.value());
            }
        }
        changed_.notify_all();
        for (const std::string& line : lines) log(line);

        if (error) {
            if (!sleepFor(backoff)) return;
            backoff = std::min(backoff * 2, settings_.retryMax);
            continue;
        }
        backoff = settings_.retryInitial;
        const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started);
        if (elapsed < settings_.captureInterval && !sleepFor(settings_.captureInterval - elapsed)) return;
    }
}

void LiveEnvironment::submitLoop() {
    const auto poll = std::max(std::chrono::milliseconds(1), settings_.stallTimeout / 4);
    for (;;) {
        std::optional<EnvironmentCapture> next;
        std::string stallLine;
        {
            std::unique_lock lock(mutex_);
            changed_.wait_for(lock, poll, [&] { return stopping_ || mailbox_.has_value(); });
            if (stopping_) return;
            if (capturing_ && !stats_.stalled && std::chrono::steady_clock::now() - captureStarted_ > settings_.stallTimeout) {
                stats_.stalled = true;
                ++stats_.stalls;
                stallLine = "environment source '" + description_ + "' has not delivered for " +
                            std::to_string(settings_.stallTimeout.count()) + " ms; keeping the last good environment";
            }
            if (mailbox_) {
                next = std::move(mailbox_);
                mailbox_.reset();
            }
        }
        if (!stallLine.empty()) {
            changed_.notify_all();
            log(stallLine);
        }
        if (!next) continue;
        sink_(*next);
        {
            std::lock_guard lock(mutex_);
            ++stats_.submitted;
            stats_.lastSubmittedSequence = next->sequence;
        }
        changed_.notify_all();
    }
}

}  // namespace glint
