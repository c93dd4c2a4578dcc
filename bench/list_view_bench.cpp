// <list-view> on the headless backend (llvmpipe without a GPU), each measurement beside its baseline in the same
// run (bench/README.md has the numbers):
//   FirstFrame/N: loading the markup, filling its list with N rows from C++ (ListModel::reset, rows made before the
//     clock starts) and drawing the first frame, for 100 rows (the baseline) and 100,000; the heap the scene holds
//     once drawn (glibc's mallinfo2: bytes in use, after minus before) goes to `heap_mib`, the fill alone to
//     `fill_ms`, and the operator new calls of the first frame alone (layout and draw) to `frame_allocations`.
//   ScrollOnePixel/K: a list view of 1,000 rows moved 1 px a frame by the wheel and drawn by renderIfChanged (K 1)
//     against the same screen left still and drawn whole by render() (K 0, the baseline); median frame time.
//   ScrollAllocations/N: N frames of 1 px (down N/2 pixels and back), operator new calls per frame over the first
//     and the last tenth (allocation_count.h), at 640x360 so that 10,000 frames run in minutes here.
//   InsertInTheMiddle: ListModel::insert of one row at 50,000 of 100,000, then the layout of the next frame, with
//     the rows touched (rows built, and properties set from a row, by the list view: RowCounts) per insert.
// Run with LP_NUM_THREADS=2.
#include <glint/Lighting.h>
#include <glint/ListModel.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "allocation_count.h"
#include "markup/ui_internals.h"
#include "widgets/list_view.h"
#include "widgets/ui_tree.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <string>
#include <vector>

namespace glint {
namespace {

constexpr const char* kLibrary = R"(<ui width="1280" height="720" background="#1c2430">
  <data>
    <list name="library.tracks">
      <field name="title" type="text"/><field name="artist" type="text"/><field name="length" type="number"/>
    </list>
  </data>
  <column padding="40" spacing="12" width="fill" height="fill">
    <label text="Library" font-size="28"/>
    <list-view id="tracks" model="{library.tracks}" row-height="40" spacing="4" width="fill" height="fill">
      <row spacing="12" width="fill">
        <button text="Play" width="96" height="36"/>
        <label text="{item.title} - {item.artist}" font-size="18"/>
        <label text="{item.length} s" font-size="18" color="#a0a8b0"/>
      </row>
    </list-view>
  </column>
</ui>)";

std::vector<ListRow> generatedRows(std::size_t count) {
    std::vector<ListRow> rows;
    rows.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        rows.push_back({{"title", "Track " + std::to_string(i)},
                        {"artist", "Artist " + std::to_string(i % 97)},
                        {"length", 120 + static_cast<double>(i % 300)}});
    }
    return rows;
}

struct Scene {
    std::unique_ptr<Ui> ui;
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<RenderBackend> backend;
    std::unique_ptr<Renderer> renderer;
};

Scene openScene(PixelSize size) {
    Scene scene;
    UiLoadResult loaded = Ui::loadString(kLibrary, "list_view_bench.xml");
    if (!loaded.ui) {
        std::fprintf(stderr, "%s\n", loaded.diagnostics.empty() ? "no ui" : formatDiagnostic(loaded.diagnostics[0]).c_str());
        std::exit(1);
    }
    scene.ui = std::move(loaded.ui);
    scene.lighting = Lighting::Builder().reflectionWidth(256).build().value();
    scene.backend = createHeadlessBackend(size).value();
    scene.renderer = Renderer::create(*scene.backend).value();
    return scene;
}

void fill(Scene& scene, const std::vector<ListRow>& rows) {
    if (!scene.ui->list("library.tracks").value().reset(rows)) std::exit(1);
}

// Bytes the heap holds in use (small blocks and mapped ones): what the program keeps, not what the allocator
// has taken from the system and would reuse.
double heapInUseMib() {
    const struct mallinfo2 info = mallinfo2();
    return static_cast<double>(info.uordblks + info.hblkhd) / (1024.0 * 1024.0);
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void BM_ListViewFirstFrame(benchmark::State& state) {
    const std::vector<ListRow> rows = generatedRows(static_cast<std::size_t>(state.range(0)));
    double fillMs = 0.0, heap = 0.0;
    std::size_t frameAllocations = 0;
    for (auto _ : state) {
        const double before = heapInUseMib();
        Scene scene = openScene({1280, 720});
        const auto filling = std::chrono::steady_clock::now();
        fill(scene, rows);
        fillMs = millisecondsSince(filling);
        const bench::AllocationCount drawing = bench::allocationsSoFar();
        scene.renderer->render(*scene.ui, *scene.lighting);
        scene.backend->present();
        frameAllocations = bench::allocationsSoFar().calls - drawing.calls;
        heap = heapInUseMib() - before;
    }
    state.counters["fill_ms"] = fillMs;
    state.counters["heap_mib"] = heap;
    state.counters["frame_allocations"] = static_cast<double>(frameAllocations);
}
BENCHMARK(BM_ListViewFirstFrame)->Arg(100)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// Frames timed one by one; the median goes to `median_ms`, operator new calls per frame to `allocations`.
template <typename Frame>
void timeFrames(benchmark::State& state, Scene& scene, Frame frame) {
    std::vector<double> times;
    const bench::AllocationCount before = bench::allocationsSoFar();
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        frame();
        scene.backend->present();
        times.push_back(millisecondsSince(start));
    }
    const bench::AllocationCount after = bench::allocationsSoFar();
    std::sort(times.begin(), times.end());
    state.counters["median_ms"] = times[times.size() / 2];
    state.counters["allocations"] = static_cast<double>(after.calls - before.calls) / static_cast<double>(times.size());
}

void BM_ListViewScrollOnePixel(benchmark::State& state) {
    Scene scene = openScene({1280, 720});
    fill(scene, generatedRows(1000));
    scene.renderer->render(*scene.ui, *scene.lighting);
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
BENCHMARK(BM_ListViewScrollOnePixel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(60);

void BM_ListViewScrollAllocations(benchmark::State& state) {
    Scene scene = openScene({640, 360});
    fill(scene, generatedRows(1000));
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
BENCHMARK(BM_ListViewScrollAllocations)->Arg(1000)->Arg(10000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_ListViewInsertInTheMiddle(benchmark::State& state) {
    UiLoadResult loaded = Ui::loadString(kLibrary, "list_view_bench.xml");
    Ui& ui = *loaded.ui;
    ListModel tracks = ui.list("library.tracks").value();
    if (!tracks.reset(generatedRows(100000))) std::exit(1);
    ui.layout({1280, 720});
    const ListView& view = *UiInternals::tree(ui).listViews.front();
    const RowCounts before = view.counts();
    std::size_t inserts = 0;
    for (auto _ : state) {
        if (!tracks.insert(50000, {{"title", "Inserted"}})) std::exit(1);
        ui.layout({1280, 720});
        ++inserts;
    }
    const RowCounts after = view.counts();
    state.counters["rows_built"] = static_cast<double>(after.widgetsBuilt - before.widgetsBuilt) / static_cast<double>(inserts);
    state.counters["properties_set"] = static_cast<double>(after.propertiesSet - before.propertiesSet) / static_cast<double>(inserts);
}
BENCHMARK(BM_ListViewInsertInTheMiddle)->Unit(benchmark::kMicrosecond)->Iterations(1000);

// The baseline of the insert: the same list with no view following it.
void BM_ListModelInsertInTheMiddle(benchmark::State& state) {
    UiLoadResult loaded = Ui::loadString(R"(<ui><data><list name="library.tracks"><field name="title" type="text"/>
      <field name="artist" type="text"/><field name="length" type="number"/></list></data></ui>)", "model.xml");
    ListModel tracks = loaded.ui->list("library.tracks").value();
    if (!tracks.reset(generatedRows(100000))) std::exit(1);
    for (auto _ : state) {
        if (!tracks.insert(50000, {{"title", "Inserted"}})) std::exit(1);
    }
}
BENCHMARK(BM_ListModelInsertInTheMiddle)->Unit(benchmark::kMicrosecond)->Iterations(1000);

}  // namespace
}  // namespace glint

BENCHMARK_MAIN();
