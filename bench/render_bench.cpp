// Frame cost of the renderer on the headless backend (llvmpipe without a GPU), each case beside a baseline in
// the same run. A frame is timed from the draw call to glFinish (present); what else each case includes:
//   - the showcase (glass blurring what is behind it, text, bloom) against the same layout with every material
//     and the glass panel made plastic (BM_ShowcaseFramePlasticBaseline): still lit by the environment, only
//     without metals, glass and its blur, so the ratio is what the showcase's materials and glass cost over the
//     simplest lit surface, not what lighting costs;
//   - the showcase with its glass panel lensing (liquid-glass: a rim that bends by Snell's law, dispersion, a
//     light frost) against the same showcase in today's frosted glass (BM_ShowcaseGlass/0), and ten lensing
//     tiles over a photograph against one (BM_GlassTiles): the tiles stand apart, so both frames take one
//     backdrop capture (docs/architecture.md, "Glass"). Before timing, each pair's frames are checked: one capture
//     each, the glass drawn (frames differ from the plastic showcase or the one-tile frame where glass is), and the
//     first tile the same to the bit alone as among ten;
//   - the three liquid-glass drops of samples/control-centre/control-centre-drops.xml closed up and fused in their
//     glass group (one merged glass whose shader evaluates all three distances over the group's bounds) against
//     the same three drops at the same places, each glass on its own (BM_GlassGroup/0);
//   - 1000 lit buttons against 100: the ratio shows how the frame scales with the widget count;
//   - the showcase at 640x360, 1280x720 and 1920x1080: how it scales with resolution;
//   - a cold start (BM_ColdStartFirstFrame): a new headless context and renderer (so every program is compiled
//     again), the markup read and built, the raw .hdr probe read and baked, the maps uploaded, one frame drawn.
//     Mesa's on-disk shader cache still serves the compiles unless MESA_SHADER_CACHE_DISABLE=true;
//   - a new probe's first frame on a warm renderer (BM_NewProbeFirstFrame: read, bake, upload, draw, with the
//     programs already compiled), its lighting part alone, and the upload of a new map set;
//   - the dashboard with one toggle flipped every frame, drawn by renderIfChanged (only the toggle's part of the
//     scene again) against render (all of it);
//   - an idle frame (BM_IdleFrameSkipped): renderIfChanged over a showcase that did not change lays it out,
//     describes the frame and finds it equal to the last one drawn, drawing nothing, against Ui::layout alone;
//     its `allocations` counter is operator new calls per frame (allocation_count.h).
// Run with LP_NUM_THREADS=2 to match a two-core device; bench/README.md has the numbers.
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "allocation_count.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace glint {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream file(path);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

std::string showcasePath() { return std::string(GLINT_SOURCE_DIR) + "/samples/showcase/showcase.xml"; }

// The showcase with every material made plastic and the glass panel a plastic one: the same geometry and text,
// lit by the same environment, without metals, glass or blur.
std::string plasticShowcase() {
    std::string markup = readFile(showcasePath());
    markup = std::regex_replace(markup, std::regex("material=\"[a-z-]+\""), "material=\"plastic\"");
    markup = std::regex_replace(markup, std::regex("<glass-panel "), "<glass-panel material=\"plastic\" ");
    return markup;
}

// The showcase with its glass panel lensing instead of frosted.
std::string lensingShowcase() {
    return std::regex_replace(readFile(showcasePath()), std::regex("<glass-panel "),
                              "<glass-panel material=\"liquid-glass\" ");
}

// `count` (1..10) lensing tiles of 140x140, 80 pixels apart (farther than their reads), over a photograph.
std::string glassTiles(int count) {
    std::string markup = "<ui width=\"1280\" height=\"720\" bloom=\"0\"><stack width=\"fill\" height=\"fill\" align=\"center\">"
                         "<image src=\"sunset.png\" width=\"fill\" height=\"fill\"/>"
                         "<grid columns=\"5\" spacing=\"80\">";
    for (int i = 0; i < 10; ++i) {
        markup += i < count ? "<glass-panel material=\"liquid-glass\" width=\"140\" height=\"140\" corner-radius=\"28\"/>"
                            : "<spacer width=\"140\" height=\"140\"/>";
    }
    return markup + "</grid></stack></ui>";
}

std::string buttonGrid(int count) {
    std::string markup = "<ui width=\"1280\" height=\"720\"><grid columns=\"40\" spacing=\"2\" padding=\"4\" width=\"fill\">";
    for (int i = 0; i < count; ++i) markup += "<button width=\"28\" height=\"24\" corner-radius=\"8\" bevel-width=\"4\"/>";
    return markup + "</grid></ui>";
}

struct Scene {
    std::unique_ptr<Ui> ui;
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<RenderBackend> backend;
    std::unique_ptr<Renderer> renderer;
};

Scene makeScene(const std::string& markup, PixelSize size, const std::string& path = showcasePath()) {
    Scene scene;
    scene.ui = Ui::loadString(markup, path).ui;
    scene.lighting = Lighting::Builder().build().value();
    scene.backend = createHeadlessBackend(size).value();
    scene.renderer = Renderer::create(*scene.backend).value();
    return scene;
}

// Times `drawFrame` (which draws one frame of `scene`) after one warm frame: shaders, atlas, targets.
template <class DrawFrame>
void timeFrames(benchmark::State& state, Scene& scene, DrawFrame drawFrame) {
    if (!scene.ui) {
        state.SkipWithError("the UI did not load");
        return;
    }
    scene.renderer->render(*scene.ui, *scene.lighting);
    scene.backend->present();
    for (auto _ : state) {
        drawFrame();
        scene.backend->present();  // glFinish: the frame is done when the timer stops
    }
}

void renderFrames(benchmark::State& state, Scene& scene) {
    timeFrames(state, scene, [&scene] { scene.renderer->render(*scene.ui, *scene.lighting); });
}

void BM_ShowcaseFrame(benchmark::State& state) {
    const PixelSize size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
    Scene scene = makeScene(readFile(showcasePath()), size);
    renderFrames(state, scene);
}
BENCHMARK(BM_ShowcaseFrame)->Args({640, 360})->Args({1280, 720})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ShowcaseFramePlasticBaseline(benchmark::State& state) {
    Scene scene = makeScene(plasticShowcase(), {1280, 720});
    renderFrames(state, scene);
}
BENCHMARK(BM_ShowcaseFramePlasticBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

// One frame of `markup` at 1280x720, read back, and how many backdrop captures it took.
struct CheckedFrame {
    Rgba8Image pixels;
    int captures = -1;
};
CheckedFrame drawChecked(const std::string& markup, const std::string& path) {
    Scene scene = makeScene(markup, {1280, 720}, path);
    if (!scene.ui || !scene.renderer->render(*scene.ui, *scene.lighting)) return {};
    return {scene.renderer->readPixels(), scene.renderer->lastBackdropCaptures()};
}

// Pixels whose channels differ by more than `tolerance` inside [x0, x1) x [y0, y1) of two frames of one size.
long differingPixels(const Rgba8Image& a, const Rgba8Image& b, int tolerance, int x0 = 0, int y0 = 0, int x1 = 1280,
                     int y1 = 720) {
    long count = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            count += std::abs(p.r - q.r) > tolerance || std::abs(p.g - q.g) > tolerance || std::abs(p.b - q.b) > tolerance;
        }
    }
    return count;
}

// What the glass pairs compare must be drawn as they say, not only timed: an empty string when it is.
std::string glassFramesProblem() {
    const CheckedFrame frosted = drawChecked(readFile(showcasePath()), showcasePath());
    const CheckedFrame lensing = drawChecked(lensingShowcase(), showcasePath());
    const CheckedFrame plastic = drawChecked(plasticShowcase(), showcasePath());
    if (frosted.captures != 1 || lensing.captures != 1) return "a showcase frame did not take one backdrop capture";
    // The panel covers about a sixth of the frame; its glass must show, and the two glasses must differ.
    const long panel = 1280L * 720L / 10;
    if (differingPixels(frosted.pixels, plastic.pixels, 8) < panel || differingPixels(lensing.pixels, plastic.pixels, 8) < panel) {
        return "the showcase's glass panel looks plastic";
    }
    if (differingPixels(lensing.pixels, frosted.pixels, 8) < panel / 4) return "the lensing panel looks frosted";
    const std::string tilesPath = std::string(GLINT_SOURCE_DIR) + "/samples/control-centre/tiles.xml";
    const CheckedFrame one = drawChecked(glassTiles(1), tilesPath), ten = drawChecked(glassTiles(10), tilesPath);
    if (one.captures != 1 || ten.captures != 1) return "a tile frame did not take one backdrop capture";
    // The grid is 1020x360, centred: the first tile at (130, 180).
    if (differingPixels(one.pixels, ten.pixels, 0, 128, 178, 272, 322) != 0) {
        return "the first tile differs between one tile and ten";
    }
    for (int tile = 1; tile < 10; ++tile) {
        const int x = 130 + (tile % 5) * 220, y = 180 + (tile / 5) * 220;
        // The flat middle of a lensing tile passes the photograph nearly as it is; its rim bends and reflects, and
        // differs from the bare photograph by more than 8/255 at 870-1660 of the tile's pixels.
        if (differingPixels(one.pixels, ten.pixels, 8, x, y, x + 140, y + 140) < 500) {
            return "tile " + std::to_string(tile) + " of ten is not drawn where it should be";
        }
    }
    return "";
}

void skipUnlessGlassFramesHold(benchmark::State& state) {
    static const std::string problem = glassFramesProblem();
    if (!problem.empty()) state.SkipWithError(problem.c_str());
}

// state.range(0): 1 lensing glass, 0 the showcase's frosted glass (the baseline).
void BM_ShowcaseGlass(benchmark::State& state) {
    skipUnlessGlassFramesHold(state);
    Scene scene = makeScene(state.range(0) ? lensingShowcase() : readFile(showcasePath()), {1280, 720});
    renderFrames(state, scene);
}
BENCHMARK(BM_ShowcaseGlass)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// state.range(0): the lensing tiles over the photograph, 1 (the baseline) or 10.
void BM_GlassTiles(benchmark::State& state) {
    skipUnlessGlassFramesHold(state);
    Scene scene = makeScene(glassTiles(static_cast<int>(state.range(0))), {1280, 720},
                            std::string(GLINT_SOURCE_DIR) + "/samples/control-centre/tiles.xml");
    renderFrames(state, scene);
}
BENCHMARK(BM_GlassTiles)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();

std::string dropsPath() { return std::string(GLINT_SOURCE_DIR) + "/samples/control-centre/control-centre-drops.xml"; }

// The control centre's drops closed up: in their glass group, or (`grouped` false) in a plain stack, each its own glass.
std::string closedDrops(bool grouped) {
    std::string markup = std::regex_replace(readFile(dropsPath()), std::regex("default=\"false\""), "default=\"true\"");
    if (grouped) return markup;
    markup = std::regex_replace(markup, std::regex("<glass-group id=\"media\" spacing=\"22\">"), "<stack id=\"media\">");
    return std::regex_replace(markup, std::regex("</glass-group>"), "</stack>");
}

// state.range(0): 1 the drops fused in their group, 0 each its own glass (the baseline).
void BM_GlassGroup(benchmark::State& state) {
    Scene scene = makeScene(closedDrops(state.range(0) != 0), {1280, 720}, dropsPath());
    renderFrames(state, scene);
}
BENCHMARK(BM_GlassGroup)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LitButtons(benchmark::State& state) {
    Scene scene = makeScene(buttonGrid(static_cast<int>(state.range(0))), {1280, 720});
    renderFrames(state, scene);
}
BENCHMARK(BM_LitButtons)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

// state.range(0): 1 renderIfChanged, 0 render (the baseline).
void BM_DashboardToggleFlipped(benchmark::State& state) {
    Scene scene = makeScene(readFile(std::string(GLINT_SOURCE_DIR) + "/samples/dashboard/dashboard.xml"), {1280, 720});
    const bool onlyWhatChanged = state.range(0) != 0;
    bool on = false;
    timeFrames(state, scene, [&] {
        on = !on;
        (void)scene.ui->setProperty("hall", "checked", on ? "true" : "false");
        scene.ui->update(1.0);  // the knob's transition done: one change per frame
        if (onlyWhatChanged) scene.renderer->renderIfChanged(*scene.ui, *scene.lighting);
        else scene.renderer->render(*scene.ui, *scene.lighting);
    });
}
BENCHMARK(BM_DashboardToggleFlipped)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// state.range(0): 1 renderIfChanged with nothing changed, 0 Ui::layout alone (the baseline).
void BM_IdleFrameSkipped(benchmark::State& state) {
    Scene scene = makeScene(readFile(showcasePath()), {1280, 720});
    const bool describeFrame = state.range(0) != 0;
    scene.renderer->render(*scene.ui, *scene.lighting);
    const bench::AllocationCount before = bench::allocationsSoFar();
    for (auto _ : state) {
        if (describeFrame) benchmark::DoNotOptimize(scene.renderer->renderIfChanged(*scene.ui, *scene.lighting));
        else scene.ui->layout({1280, 720});
    }
    const bench::AllocationCount after = bench::allocationsSoFar();
    state.counters["allocations"] = static_cast<double>(after.calls - before.calls) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_IdleFrameSkipped)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_EmptyFrame(benchmark::State& state) {
    Scene scene = makeScene(state.range(0) ? "<ui width=\"1280\" height=\"720\"/>" : "<ui width=\"1280\" height=\"720\" bloom=\"0\"/>", {1280, 720});
    renderFrames(state, scene);
}
BENCHMARK(BM_EmptyFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

std::string probePath() { return std::string(GLINT_SOURCE_DIR) + "/assets/probes/studio_small_03_256.hdr"; }

// Everything between an application's start (no context, no programs) and its first finished frame: a new
// context and renderer, the markup, the raw probe read and baked, the upload and the draw.
void BM_ColdStartFirstFrame(benchmark::State& state) {
    for (auto _ : state) {
        std::unique_ptr<RenderBackend> backend = createHeadlessBackend({1280, 720}).value();
        std::unique_ptr<Renderer> renderer = Renderer::create(*backend).value();
        std::unique_ptr<Ui> ui = Ui::loadFile(showcasePath()).ui;
        std::unique_ptr<Lighting> lighting = Lighting::Builder().source(probePath()).build().value();
        renderer->render(*ui, *lighting);
        backend->present();
    }
}
BENCHMARK(BM_ColdStartFirstFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// A new probe's first frame on a renderer that has drawn the showcase once (its programs compiled): read the
// raw probe, bake, upload, draw.
void BM_NewProbeFirstFrame(benchmark::State& state) {
    std::unique_ptr<RenderBackend> backend = createHeadlessBackend({1280, 720}).value();
    std::unique_ptr<Renderer> renderer = Renderer::create(*backend).value();
    std::unique_ptr<Ui> ui = Ui::loadFile(showcasePath()).ui;
    renderer->render(*ui, *Lighting::Builder().source(probePath()).build().value());
    backend->present();
    for (auto _ : state) {
        std::unique_ptr<Lighting> lighting = Lighting::Builder().source(probePath()).build().value();
        renderer->render(*ui, *lighting);
        backend->present();
    }
}
BENCHMARK(BM_NewProbeFirstFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// The lighting part of the first frame alone: read the probe, bake its maps.
void BM_LightingFromRawHdr(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(Lighting::Builder().source(probePath()).build().value());
}
BENCHMARK(BM_LightingFromRawHdr)->Unit(benchmark::kMillisecond)->UseRealTime();

// A frame that must upload a new map set (a new generation) against one that reuses the resident set.
void BM_FrameWithNewMapSet(benchmark::State& state) {
    Scene scene = makeScene(buttonGrid(1), {64, 64});
    const std::shared_ptr<const EnvironmentMaps> maps = scene.lighting->maps();
    scene.renderer->render(*scene.ui, *scene.lighting);
    for (auto _ : state) {
        state.PauseTiming();
        EnvironmentMaps fresh = *maps;
        scene.lighting->submit(fresh.reflection().view(), Orientation{});  // bakes outside the timed region
        state.ResumeTiming();
        scene.renderer->render(*scene.ui, *scene.lighting);
        scene.backend->present();
    }
}
BENCHMARK(BM_FrameWithNewMapSet)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FrameWithResidentMapSet(benchmark::State& state) {
    Scene scene = makeScene(buttonGrid(1), {64, 64});
    renderFrames(state, scene);
}
BENCHMARK(BM_FrameWithResidentMapSet)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace glint

BENCHMARK_MAIN();
