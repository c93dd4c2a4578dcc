// Scrolling a long view one pixel per frame on the headless backend (llvmpipe without a GPU), beside a baseline
// in the same run: the median frame drawn by renderIfChanged while a <scroll-view> of 1000 rows (a label and a
// lit button each) moves 1 px per frame (the wheel, Ui::scroll), against render() of the same screen left still
// (the whole frame drawn, every pass). The `allocations` counter is operator new calls per frame, over the
// frames of the run (allocation_count.h); BM_ScrollAllocationsOverFrames reports the calls per frame over the
// first and the last tenth of N frames, which are equal when scrolling allocates nothing that stays.
// Run with LP_NUM_THREADS=2; bench/README.md has the numbers.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "allocation_count.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace glint {
namespace {

std::string longView(int rows) {
    std::string markup =
        "<ui width=\"1280\" height=\"720\" background=\"#1c2430\"><column padding=\"40\" spacing=\"12\">"
        "<label text=\"Library\" font-size=\"28\"/>"
        "<scroll-view id=\"tracks\" width=\"fill\" height=\"fill\" spacing=\"4\">";
    for (int i = 0; i < rows; ++i) {
        markup += "<row spacing=\"12\" height=\"40\" width=\"fill\"><button text=\"Play\" width=\"96\" height=\"36\"/>"
                  "<label text=\"Track " + std::to_string(i) + " - an artist\" font-size=\"18\"/></row>";
    }
    return markup + "</scroll-view></column></ui>";
}

struct Scene {
    std::unique_ptr<Ui> ui;
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<RenderBackend> backend;
    std::unique_ptr<Renderer> renderer;
};

Scene openScene(const std::string& markup) {
    Scene scene;
    UiLoadResult loaded = Ui::loadString(markup, "scroll_bench.xml");
    if (!loaded.ui) {
        std::fprintf(stderr, "%s\n", loaded.diagnostics.empty() ? "no ui" : formatDiagnostic(loaded.diagnostics[0]).c_str());
        std::exit(1);
    }
    scene.ui = std::move(loaded.ui);
    scene.lighting = Lighting::Builder().reflectionWidth(256).build().value();
    scene.backend = createHeadlessBackend({1280, 720}).value();
    scene.renderer = Renderer::create(*scene.backend).value();
    return scene;
}

void finish(Scene& scene) {
    scene.backend->present();
}

// Frames timed one by one; the median goes to the counter `median_ms`.
template <typename Frame>
void timeFrames(benchmark::State& state, Scene& scene, Frame frame) {
    std::vector<double> times;
    const bench::AllocationCount before = bench::allocationsSoFar();
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        frame();
        finish(scene);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    const bench::AllocationCount after = bench::allocationsSoFar();
    std::sort(times.begin(), times.end());
    state.counters["median_ms"] = times[times.size() / 2];
    state.counters["allocations"] = static_cast<double>(after.calls - before.calls) / static_cast<double>(times.size());
}

// Arg 0: the still screen drawn whole each frame (the baseline); 1: renderIfChanged while it scrolls 1 px a frame.
void BM_ScrollOnePixelPerFrame(benchmark::State& state) {
    Scene scene = openScene(longView(1000));
    scene.renderer->render(*scene.ui, *scene.lighting);
    finish(scene);
    if (state.range(0) == 0) {
        timeFrames(state, scene, [&] { scene.renderer->render(*scene.ui, *scene.lighting); });
    } else {
        timeFrames(state, scene, [&] {
            scene.ui->scroll("tracks", 0.0f, -1.0f);
            scene.ui->update(1.0 / 60.0);
            scene.renderer->renderIfChanged(*scene.ui, *scene.lighting);
        });
        state.counters["redrawn_share"] = scene.renderer->lastRedrawnShare();
    }
}
BENCHMARK(BM_ScrollOnePixelPerFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(300);

// N frames of 1 px each (down N/2 pixels and back, so that the content always moves): operator new calls per
// frame over the first tenth of the frames and over the last tenth.
void BM_ScrollAllocationsOverFrames(benchmark::State& state) {
    Scene scene = openScene(longView(1000));
    const int frames = static_cast<int>(state.range(0)), tenth = frames / 10;
    for (auto _ : state) {
        std::size_t first = 0, last = 0;
        for (int frame = 0; frame < frames; ++frame) {
            const bench::AllocationCount before = bench::allocationsSoFar();
            scene.ui->scroll("tracks", 0.0f, frame < frames / 2 ? -1.0f : 1.0f);
            scene.ui->update(1.0 / 60.0);
            scene.renderer->renderIfChanged(*scene.ui, *scene.lighting);
            const std::size_t calls = bench::allocationsSoFar().calls - before.calls;
            if (frame < tenth) first += calls;
            if (frame >= frames - tenth) last += calls;
        }
        state.counters["first_tenth_per_frame"] = static_cast<double>(first) / tenth;
        state.counters["last_tenth_per_frame"] = static_cast<double>(last) / tenth;
    }
}
BENCHMARK(BM_ScrollAllocationsOverFrames)->Arg(1000)->Arg(10000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace glint

BENCHMARK_MAIN();
