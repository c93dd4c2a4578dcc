#include "scene/live_environment.h"

#include "capture/camera_environment.h"
#include "capture/src/fault_injection.h"

#include "capture_test_support.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace glint {
namespace {

using namespace std::chrono_literals;
using capture::FaultEvent;
using capture::FaultKind;

// Fast retries and a short stall timeout keep the suite quick; no assertion depends on how long anything took.
LiveEnvironmentSettings fastSettings(std::vector<std::string>& lines, std::mutex& mutex) {
    LiveEnvironmentSettings settings;
    settings.retryInitial = 2ms;
    settings.retryMax = 10ms;
    settings.stallTimeout = 40ms;
    settings.log = [&](const std::string& line) {
        std::lock_guard lock(mutex);
        lines.push_back(line);
    };
    return settings;
}

struct Harness {
    std::vector<std::string> lines;
    std::mutex mutex;
    std::vector<std::uint64_t> submitted;  // sequences, in order
    std::unique_ptr<LiveEnvironment> live;
    std::chrono::milliseconds stallTimeout{40};

    void start(std::unique_ptr<EnvironmentSource> source) {
        LiveEnvironmentSettings settings = fastSettings(lines, mutex);
        settings.stallTimeout = stallTimeout;
        live = std::make_unique<LiveEnvironment>(
            std::move(source),
            [this](const EnvironmentCapture& capture) {
                std::lock_guard lock(mutex);
                submitted.push_back(capture.sequence);
            },
            std::move(settings));
    }
    std::size_t logged(const std::string& word) {
        std::lock_guard lock(mutex);
        std::size_t n = 0;
        for (const std::string& line : lines) n += line.find(word) != std::string::npos;
        return n;
    }
};

std::unique_ptr<EnvironmentSource> faultySource(FaultEvent event) {
    Result<std::unique_ptr<capture::RigSource>> rig = capture::openRigSource(testing::smallVirtual());
    EXPECT_TRUE(rig.ok());
    auto faulty = std::make_unique<capture::FaultInjectingRig>(std::move(rig.value()), std::vector<FaultEvent>{event});
    Result<SourceSpec> spec = parseSourceSpec(testing::smallVirtual());
    Result<camera::PipelineSettings> settings = capture::pipelineSettingsFor(spec.value(), *faulty);
    Result<camera::CameraPipeline> pipeline = camera::CameraPipeline::build(settings.value());
    EXPECT_TRUE(pipeline.ok());
    return std::make_unique<capture::CameraEnvironmentSource>(std::move(faulty), std::move(pipeline.value()), "faulty");
}

// Each fault: good captures first, then 6 bad grabs, then good again. The runtime keeps the last good environment
// (nothing bad reaches the sink), logs the failure once and the recovery once, and submits again afterwards.
void checkFault(FaultKind kind) {
    Harness harness;
    FaultEvent event{kind, 2, 6, 120ms};
    if (kind == FaultKind::Stall) {
        // A good capture must stay well inside the timeout even instrumented by a sanitizer on a loaded machine,
        // or it is reported as a second stall.
        event.count = 1;
        event.stall = 750ms;
        harness.stallTimeout = 250ms;
    }
    harness.start(faultySource(event));
    const bool recovered = harness.live->waitFor(
        [&](const LiveEnvironmentStats& s) { return s.captured >= 5 && s.submitted >= 4 && (kind == FaultKind::Stall ? s.stalls >= 1 : s.recoveries >= 1); },
        20s);
    harness.live->stop();
    const LiveEnvironmentStats stats = harness.live->stats();
    std::printf("%s: captured %llu, submitted %llu, failed %llu, recoveries %llu, stalls %llu; log lines: %zu failed, %zu "
                "recovered, %zu stalled; last error: %s\n", std::string(capture::faultKindName(kind)).c_str(),
                (unsigned long long)stats.captured, (unsigned long long)stats.submitted, (unsigned long long)stats.failedCaptures,
                (unsigned long long)stats.recoveries, (unsigned long long)stats.stalls, harness.logged("failed"),
                harness.logged("recovered"), harness.logged("not delivered"), stats.lastError.c_str());
    EXPECT_TRUE(recovered);
    if (kind == FaultKind::Stall) {
        EXPECT_EQ(stats.failedCaptures, 0u);
        EXPECT_EQ(harness.logged("not delivered"), 1u) << "a stall is logged once";
        EXPECT_EQ(harness.logged("answered again"), 1u);
    } else {
        EXPECT_EQ(stats.failedCaptures, 6u);
        EXPECT_EQ(harness.logged("failed"), 1u) << "six failed grabs, one log line";
        EXPECT_EQ(harness.logged("recovered"), 1u);
        EXPECT_FALSE(stats.failing);
    }
    // Only good captures were submitted, in order: the grabs 2..7 never reach the sink.
    std::lock_guard lock(harness.mutex);
    for (std::size_t i = 1; i < harness.submitted.size(); ++i) EXPECT_GT(harness.submitted[i], harness.submitted[i - 1]);
}

TEST(LiveEnvironmentFaults, DisconnectKeepsLastGoodLogsOnceAndRecovers) { checkFault(FaultKind::Disconnect); }
TEST(LiveEnvironmentFaults, StallIsReportedOnceAndRenderingGoesOn) { checkFault(FaultKind::Stall); }
TEST(LiveEnvironmentFaults, ShortFrameIsRejectedAndRecovers) { checkFault(FaultKind::ShortFrame); }
TEST(LiveEnvironmentFaults, WrongSizeIsRejectedAndRecovers) { checkFault(FaultKind::WrongSize); }
TEST(LiveEnvironmentFaults, CorruptDataIsRejectedAndRecovers) { checkFault(FaultKind::CorruptData); }
TEST(LiveEnvironmentFaults, NonFiniteExposureIsRejectedAndRecovers) { checkFault(FaultKind::NonFinite); }

// A source whose radiance turns NaN/Inf for a while: caught before Lighting::submit.
class PoisonedSource final : public EnvironmentSource {
public:
    Result<EnvironmentCapture> capture() override {
        EnvironmentCapture capture{RadianceImage(16, 8, glm::vec3(0.5f)), Orientation{}, 0.0, count_, {}};
        if (count_ >= 2 && count_ < 5) capture.equirect.at(3, 4).y = count_ % 2 ? std::numeric_limits<float>::infinity() : std::nanf("");
        ++count_;
        return capture;
    }
    std::string describe() const override { return "poisoned"; }
    bool live() const override { return true; }

private:
    std::uint64_t count_ = 0;
};

TEST(LiveEnvironmentFaults, NonFiniteRadianceNeverReachesTheSink) {
    Harness harness;
    harness.start(std::make_unique<PoisonedSource>());
    EXPECT_TRUE(harness.live->waitFor([](const LiveEnvironmentStats& s) { return s.recoveries >= 1 && s.submitted >= 3; }, 20s));
    harness.live->stop();
    const LiveEnvironmentStats stats = harness.live->stats();
    std::printf("NaN/Inf radiance: failed %llu (expected 3), log lines %zu; last error: %s\n", (unsigned long long)stats.failedCaptures,
                harness.logged("failed"), stats.lastError.c_str());
    EXPECT_EQ(stats.failedCaptures, 3u);
    EXPECT_EQ(harness.logged("failed"), 1u);
    std::lock_guard lock(harness.mutex);
    for (std::uint64_t sequence : harness.submitted) EXPECT_TRUE(sequence < 2 || sequence >= 5) << sequence;
}

// A sink slower than the source: frames are dropped, the newest wins, and every capture is accounted for.
TEST(LiveEnvironment, FramesFasterThanTheBakeAreDroppedNewestWins) {
    std::vector<std::string> lines;
    std::mutex mutex;
    std::vector<std::uint64_t> submitted;
    std::atomic<bool> release{false};
    std::atomic<bool> firstHeld{false};
    std::atomic<std::uint64_t> firstSequence{0};
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(testing::smallVirtual("size=16x12&map=32&supersample=1"));
    ASSERT_TRUE(source.ok()) << source.error();
    LiveEnvironment live(
        std::move(source.value()),
        [&](const EnvironmentCapture& capture) {
            {
                std::lock_guard lock(mutex);
                submitted.push_back(capture.sequence);
            }
            // The first bake is held until several captures have queued up behind it.
            if (!firstHeld) {
                firstSequence = capture.sequence;
                firstHeld = true;
                while (!release) std::this_thread::sleep_for(1ms);
            }
        },
        fastSettings(lines, mutex));
    // Hold the first bake until five more captures have arrived behind it (threads may start in any order, so the
    // count starts from the capture the first bake took).
    ASSERT_TRUE(live.waitFor([](const LiveEnvironmentStats& s) { return s.captured >= 1; }, 20s));
    ASSERT_TRUE(live.waitFor([&](const LiveEnvironmentStats& s) { return firstHeld.load() && s.captured >= firstSequence.load() + 6; }, 20s));
    release = true;
    ASSERT_TRUE(live.waitFor([](const LiveEnvironmentStats& s) { return s.submitted >= 3; }, 20s));
    live.stop();
    const LiveEnvironmentStats stats = live.stats();
    std::printf("captured %llu, submitted %llu, dropped %llu\n", (unsigned long long)stats.captured, (unsigned long long)stats.submitted,
                (unsigned long long)stats.dropped);
    EXPECT_GE(stats.dropped, 4u) << "five captures arrived during one bake";
    EXPECT_LE(stats.captured - stats.submitted - stats.dropped, 1u) << "at most one capture waits in the mailbox";
    std::lock_guard lock(mutex);
    ASSERT_GE(submitted.size(), 2u);
    EXPECT_GE(submitted[1], submitted[0] + 5) << "the second bake takes the newest capture, not the next one";
}

TEST(LiveEnvironment, FeedsLightingWithoutBlockingTheCaller) {
    Result<std::unique_ptr<Lighting>> lighting =
        Lighting::Builder().source(testing::smallVirtual()).reflectionWidth(64).specularLevels(3).live(false).build();
    ASSERT_TRUE(lighting.ok()) << lighting.error();
    EXPECT_FALSE(lighting.value()->updating());
    const auto first = lighting.value()->maps();
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(testing::smallVirtual("path=turn"));
    ASSERT_TRUE(source.ok());
    std::vector<std::string> lines;
    std::mutex mutex;
    LiveEnvironment live(std::move(source.value()), *lighting.value(), fastSettings(lines, mutex));
    EXPECT_TRUE(live.waitFor([](const LiveEnvironmentStats& s) { return s.submitted >= 2; }, 20s));
    live.stop();
    EXPECT_NE(lighting.value()->maps(), first);
}

TEST(LiveEnvironment, LightingBuiltOnALiveSourceUpdatesItself) {
    Result<std::unique_ptr<Lighting>> lighting =
        Lighting::Builder().source(testing::smallVirtual("path=turn")).reflectionWidth(64).specularLevels(3).build();
    ASSERT_TRUE(lighting.ok()) << lighting.error();
    EXPECT_TRUE(lighting.value()->updating());
    const std::uint64_t first = lighting.value()->maps()->generation;
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (lighting.value()->maps()->generation < first + 3 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(10ms);
    }
    const std::uint64_t reached = lighting.value()->maps()->generation;
    std::printf("maps generation %llu -> %llu with no call but maps()\n", static_cast<unsigned long long>(first),
                static_cast<unsigned long long>(reached));
    EXPECT_GE(reached, first + 3) << "the live source did not update the maps";
    // Destroying the lighting ends its workers (a hang or a use after free here is the failure).
    lighting.value().reset();
}

TEST(LiveEnvironment, StillSourcesAreCapturedOnce) {
    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().reflectionWidth(64).specularLevels(3).build();
    ASSERT_TRUE(lighting.ok()) << lighting.error();
    EXPECT_FALSE(lighting.value()->updating()) << "the studio never changes";
}

}  // namespace
}  // namespace glint
