// The showcase drawn frame after frame while the simulated rig re-lights it as fast as it can bake and the device
// turns: resident memory and live GL objects must stay flat after a warm-up, and the frames must keep drawing new
// map sets all along. GLINT_SOAK_FRAMES sets the run length (default: a short run for CI; docs/reliability.md
// records the full 100k-frame run).
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "scene/live_environment.h"

#include "resource_meter.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace glint {
namespace {

constexpr int kDefaultFrames = 1500;
constexpr int kWarmupFrames = 200;  // caches filled, targets allocated, the allocator's arenas grown
constexpr int kCheckpoints = 10;
constexpr PixelSize kFrameSize{160, 90};
// Bakes on other threads allocate and free whole map sets; glibc keeps some of that memory per thread arena, so
// resident memory may wander by a few MiB. A leak of one map set per update would pass this within a few hundred
// updates.
constexpr double kResidentGrowthBoundMiB = 24.0;
// New map sets the frames must have drawn in every window of 100 frames after the warm-up. The rig's 64x48 capture
// and bake take about as long as a 160x90 frame, so the frames drew 53 to 92 new sets per window on a loaded
// 2-core machine (docs/reliability.md); 20 leaves room for the machine's load and fails an environment that
// stalls, stops, or updates at a quarter of that rate. A sanitizer slows Glint's bake but not the uninstrumented
// GL driver, so there the environment must only never stop.
constexpr int kWindowFrames = 100;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kResidentMemoryIsMeaningful = false;  // quarantine and shadow memory grow by design
constexpr int kLeastMapSetsPerWindow = 1;
#else
constexpr bool kResidentMemoryIsMeaningful = true;
constexpr int kLeastMapSetsPerWindow = 20;
#endif

int soakFrames() {
    const char* value = std::getenv("GLINT_SOAK_FRAMES");
    const int frames = value ? std::atoi(value) : kDefaultFrames;
    return std::max(frames, kWarmupFrames + kCheckpoints);
}

double mebibytes(std::size_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

TEST(Soak, ShowcaseUnderALiveRigKeepsMemoryAndGlObjectsFlat) {
    const std::string rigSource =
        "virtual:" + test::sourcePath("assets/probes/studio_small_03_256.hdr") + "?size=64x48&path=sway&seed=3";
    Result<std::unique_ptr<Lighting>> lighting =
        Lighting::Builder().source(rigSource).reflectionWidth(64).specularLevels(4).build();
    ASSERT_TRUE(lighting) << lighting.error();
    UiLoadResult loaded = Ui::loadFile(test::sourcePath("samples/showcase/showcase.xml"));
    ASSERT_TRUE(loaded.ui);
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend(kFrameSize);
    ASSERT_TRUE(backend) << backend.error();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*backend.value());
    ASSERT_TRUE(renderer) << renderer.error();
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(rigSource);
    ASSERT_TRUE(source) << source.error();
    LiveEnvironment live(std::move(source).value(), *lighting.value());

    const int frames = soakFrames();
    const int checkpointEvery = (frames - kWarmupFrames) / kCheckpoints;
    std::size_t residentAtWarmup = 0, residentHigh = 0;
    test::GlObjectCount objectsAtWarmup;
    GLuint nameHighWater = 0;
    int liveHigh = 0;
    std::uint64_t drawnGeneration = lighting.value()->maps()->generation;
    int newSetsInWindow = 0, windows = 0, leastNewSets = std::numeric_limits<int>::max(), mostNewSets = 0;
    const auto started = std::chrono::steady_clock::now();
    for (int frame = 0; frame < frames; ++frame) {
        const float t = static_cast<float>(frame);
        lighting.value()->setOrientation(
            Orientation::fromYawPitchRoll({0.7f * t, 12.0f * std::sin(0.01f * t), 5.0f * std::cos(0.013f * t)}));
        // The set this frame draws (the renderer takes the same newest set a moment later); a change from the
        // last frame's is a new set drawn.
        const std::uint64_t generation = lighting.value()->maps()->generation;
        if (frame >= kWarmupFrames && generation != drawnGeneration) ++newSetsInWindow;
        const Result<bool> drawn = renderer.value()->render(*loaded.ui, *lighting.value());
        ASSERT_TRUE(drawn) << "frame " << frame << ": " << drawn.error();
        backend.value()->present();
        drawnGeneration = generation;
        if (frame >= kWarmupFrames && (frame + 1 - kWarmupFrames) % kWindowFrames == 0) {
            leastNewSets = std::min(leastNewSets, newSetsInWindow);
            mostNewSets = std::max(mostNewSets, newSetsInWindow);
            ++windows;
            newSetsInWindow = 0;
        }

        const int sinceWarmup = frame + 1 - kWarmupFrames;
        if (sinceWarmup < 0 || sinceWarmup % checkpointEvery != 0) continue;
        const std::size_t resident = test::residentBytes();
        const test::GlObjectCount objects = test::countGlObjects();
        if (sinceWarmup == 0) {
            residentAtWarmup = resident;
            objectsAtWarmup = objects;
        }
        residentHigh = std::max(residentHigh, resident);
        nameHighWater = std::max(nameHighWater, objects.nameHighWater);
        liveHigh = std::max(liveHigh, objects.live);
        std::printf("frame %6d: resident %.1f MiB, %d GL objects, texture name high-water %u\n", frame + 1,
                    mebibytes(resident), objects.live, objects.nameHighWater);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const std::size_t residentAtEnd = test::residentBytes();
    live.stop();
    const LiveEnvironmentStats stats = live.stats();
    std::printf("%d frames (%dx%d) in %.1f s (%.2f ms a frame); %llu environment updates, %llu dropped, %llu failed\n"
                "resident at warm-up %.1f MiB, at end %.1f MiB, high %.1f MiB; GL objects %d at warm-up, high %d; "
                "name high-water %u\n",
                frames, kFrameSize.width, kFrameSize.height, seconds, 1000.0 * seconds / frames,
                static_cast<unsigned long long>(stats.submitted), static_cast<unsigned long long>(stats.dropped),
                static_cast<unsigned long long>(stats.failedCaptures), mebibytes(residentAtWarmup),
                mebibytes(residentAtEnd), mebibytes(residentHigh), objectsAtWarmup.live, liveHigh, nameHighWater);

    EXPECT_EQ(liveHigh, objectsAtWarmup.live) << "GL objects grew after the warm-up";
    std::printf("new map sets drawn per %d frames after the warm-up: least %d, most %d over %d windows (bound: at "
                "least %d)\n", kWindowFrames, leastNewSets, mostNewSets, windows, kLeastMapSetsPerWindow);
    ASSERT_GT(windows, 0);
    EXPECT_GE(leastNewSets, kLeastMapSetsPerWindow) << "the environment stopped updating, or slowed, during the run";
    EXPECT_EQ(stats.failedCaptures, 0u) << stats.lastError;
    if (kResidentMemoryIsMeaningful) {
        EXPECT_LE(mebibytes(residentHigh) - mebibytes(residentAtWarmup), kResidentGrowthBoundMiB)
            << "resident memory grew after the warm-up";
    }
}

}  // namespace
}  // namespace glint
