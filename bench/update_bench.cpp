// One environment update as the lighting issue defines it, beside the same pipeline written plainly with OpenCV in
// the same run: front 2 exposures + back 1 at 640x480 -> HDR -> equirect and dual maps -> SH9 + diffuse map +
// 5 specular levels. Both run on one thread. Then each stage alone, and the whole update at the map sizes the seed
// compares. The ratios (OpenCV time / Glint time) are printed after the table; bench/README.md lists the numbers.
#include "camera/camera_pipeline.h"
#include "camera/dual_hemisphere.h"
#include "capture/virtual_rig.h"
#include "lighting/diffuse_map.h"
#include "lighting/environment_baker.h"
#include "lighting/equirect.h"
#include "lighting/sh9.h"
#include "lighting/specular_chain.h"

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace glint;

constexpr int kLevels = 5;

struct Fixture {
    camera::RigFrames frames;
    camera::PipelineSettings settings;
    Fixture() {
        capture::VirtualRigSettings rig;
        rig.probePath = std::string(GLINT_SOURCE_DIR) + "/assets/probes/studio_small_03_256.hdr";
        rig.width = 640;
        rig.height = 480;
        rig.supersample = 1;
        auto source = capture::VirtualRig::open(rig);
        if (!source) {
            std::fprintf(stderr, "%s\n", source.error().c_str());
            std::exit(1);
        }
        frames = source.value()->grab().value();
        settings.rig = source.value()->rig();
    }
};
const Fixture& fixture() {
    static const Fixture instance;
    return instance;
}

camera::PipelineSettings settingsFor(int width) {
    camera::PipelineSettings settings = fixture().settings;
    settings.equirectWidth = width;
    settings.dualHeight = width / 2;
    return settings;
}

BakeSettings bakeFor(int width) {
    BakeSettings bake;
    bake.reflectionWidth = width;
    bake.specularLevels = kLevels;
    return bake;
}

// ---- Glint ----------------------------------------------------------------------------------------------------

// The whole update at a map size (state.range(0) wide): camera pipeline, then the bake the runtime runs on its map.
void GlintUpdate(benchmark::State& state) {
    const int width = static_cast<int>(state.range(0));
    auto pipeline = camera::CameraPipeline::build(settingsFor(width));
    RadianceImage equirect(width, width / 2), dual(width, width / 2);
    for (auto _ : state) {
        auto stats = pipeline.value().process(fixture().frames, equirect.view(), dual.view());
        EnvironmentMaps maps = bakeEnvironment(equirect.view(), bakeFor(width), Orientation());
        benchmark::DoNotOptimize(stats);
        benchmark::DoNotOptimize(maps.diffuse.data());
    }
}
BENCHMARK(GlintUpdate)->Arg(256)->Arg(64)->Arg(32)->Arg(16)->Unit(benchmark::kMillisecond);

// Stages of the 256x128 update.
struct Glint256 {
    RadianceImage equirect{256, 128}, dual{256, 128};
    EquirectSpectrum spectrum;
    Glint256() {
        auto pipeline = camera::CameraPipeline::build(settingsFor(256));
        (void)pipeline.value().process(fixture().frames, equirect.view(), dual.view());
        computeSpectrum(equirect.view(), spectrum);
    }
};
const Glint256& glint256() {
    static const Glint256 instance;
    return instance;
}

void GlintStageCamera(benchmark::State& state) {
    auto pipeline = camera::CameraPipeline::build(settingsFor(256));
    RadianceImage equirect(256, 128), dual(256, 128);
    for (auto _ : state) {
        auto stats = pipeline.value().process(fixture().frames, equirect.view(), dual.view());
        benchmark::DoNotOptimize(stats);
    }
}
BENCHMARK(GlintStageCamera)->Unit(benchmark::kMillisecond);

void GlintStageSpectrum(benchmark::State& state) {
    EquirectSpectrum spectrum;
    for (auto _ : state) {
        computeSpectrum(glint256().equirect.view(), spectrum);
        benchmark::DoNotOptimize(spectrum.data());
    }
}
BENCHMARK(GlintStageSpectrum)->Unit(benchmark::kMillisecond);

void GlintStageSh9(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(projectSh9(glint256().spectrum));
}
BENCHMARK(GlintStageSh9)->Unit(benchmark::kMillisecond);

void GlintStageDiffuse(benchmark::State& state) {
    RadianceImage diffuse(64, 32);
    for (auto _ : state) {
        convolveDiffuse(glint256().spectrum, diffuse.view());
        benchmark::DoNotOptimize(diffuse.data());
    }
}
BENCHMARK(GlintStageDiffuse)->Unit(benchmark::kMillisecond);

void GlintStageSpecular(benchmark::State& state) {
    for (auto _ : state) {
        std::vector<RadianceImage> chain = buildSpecularChain(glint256().equirect.view(), glint256().spectrum, kLevels);
        benchmark::DoNotOptimize(chain.data());
    }
}
BENCHMARK(GlintStageSpecular)->Unit(benchmark::kMillisecond);

// ---- OpenCV ---------------------------------------------------------------------------------------------------

// The plain pipeline: cv::MergeDebevec with the same sRGB response for the front pair, a LUT for the back frame,
// cv::remap with maps built once (the same mirror-fill taps) and a per-texel blend for the band; then SH9 by a
// loop over the texels, the seed's diffuse (resize to 8x8, 2x2 box blur, resize up) and per specular level a
// cv::resize to the level's size and a cv::GaussianBlur whose width follows the GGX alpha.
struct OpenCvPipeline {
    int width, height;
    cv::Mat response, lut, frontX, frontY, backX, backY, weight, dualX, dualY, ones;
    cv::Mat shBasis[9];  // per texel Y_lm dOmega
    cv::Ptr<cv::MergeDebevec> merge = cv::createMergeDebevec();
    std::vector<float> times;
    cv::Mat front, back, equirect, dual, both, frontMap, backMap, coarse, diffuse;
    std::vector<cv::Mat> levels = std::vector<cv::Mat>(kLevels);

    explicit OpenCvPipeline(int mapWidth) : width(mapWidth), height(mapWidth / 2) {
        const Fixture& f = fixture();
        response = cv::Mat(256, 1, CV_32FC3);
        const camera::InverseResponse srgb = camera::InverseResponse::srgb();
        for (int z = 0; z < 256; ++z) response.at<cv::Vec3f>(z) = cv::Vec3f(srgb.linear(0, z), srgb.linear(1, z), srgb.linear(2, z));
        lut = cv::Mat(1, 256, CV_32FC3);
        for (int z = 0; z < 256; ++z) lut.at<cv::Vec3f>(z) = response.at<cv::Vec3f>(z) * float(1.0 / f.frames.back[0].exposureSeconds);
        frontX.create(height, width, CV_32F), frontY.create(height, width, CV_32F), backX.create(height, width, CV_32F);
        backY.create(height, width, CV_32F), weight.create(height, width, CV_32FC3), dualX.create(height, width, CV_32F);
        dualY.create(height, width, CV_32F);
        for (cv::Mat& basis : shBasis) basis.create(height, width, CV_32F);
        for (int y = 0; y < height; ++y) {
            const float solidAngle = static_cast<float>(equirect::texelSolidAngle(y, width, height));
            for (int x = 0; x < width; ++x) {
                const glm::vec3 d = equirect::directionFromUv({(float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height)});
                const camera::CameraTap ft = camera::cameraTap(f.settings.rig.front, camera::FillMethod::Mirror, d);
                const camera::CameraTap bt = camera::cameraTap(*f.settings.rig.back, camera::FillMethod::Mirror, d);
                frontX.at<float>(y, x) = ft.x - 0.5f, frontY.at<float>(y, x) = ft.y - 0.5f;
                backX.at<float>(y, x) = bt.x - 0.5f, backY.at<float>(y, x) = bt.y - 0.5f;
                const float w = dual::frontWeight(d);
                weight.at<cv::Vec3f>(y, x) = cv::Vec3f(w, w, w);
                const glm::vec3 dd = dual::texelDirection(x, y, width, height);
                const bool left = x < height;
                const camera::CameraTap t = camera::cameraTap(left ? f.settings.rig.front : *f.settings.rig.back, camera::FillMethod::Mirror, dd);
                dualX.at<float>(y, x) = t.x - 0.5f + (left ? 0.0f : 640.0f), dualY.at<float>(y, x) = t.y - 0.5f;
                const std::array<float, 9> basis = sh9Basis(d);
                for (int i = 0; i < 9; ++i) shBasis[i].at<float>(y, x) = basis[static_cast<std::size_t>(i)] * solidAngle;
            }
        }
        ones = cv::Mat(height, width, CV_32FC3, cv::Scalar::all(1.0));
        times = {float(f.frames.front[0].exposureSeconds), float(f.frames.front[1].exposureSeconds)};
    }

    void camera() {
        const Fixture& f = fixture();
        const auto wrap = [](const camera::RawFrame& frame) {
            return cv::Mat(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.bytes.data()));
        };
        std::vector<cv::Mat> images;
        for (const auto& frame : f.frames.front) {
            cv::Mat bgr;
            cv::cvtColor(wrap(frame), bgr, cv::COLOR_RGB2BGR);
            images.push_back(bgr);
        }
        merge->process(images, front, times, response);
        cv::Mat backBgr;
        cv::cvtColor(wrap(f.frames.back[0]), backBgr, cv::COLOR_RGB2BGR);
        cv::LUT(backBgr, lut, back);
        cv::remap(front, frontMap, frontX, frontY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        cv::remap(back, backMap, backX, backY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        equirect = frontMap.mul(weight) + backMap.mul(ones - weight);
        cv::hconcat(front, back, both);
        cv::remap(both, dual, dualX, dualY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    }
    cv::Scalar sh9[9];
    void sh() {
        std::vector<cv::Mat> channels;
        cv::split(equirect, channels);
        for (int i = 0; i < 9; ++i) {
            for (int c = 0; c < 3; ++c) sh9[i][c] = channels[static_cast<std::size_t>(c)].dot(shBasis[i]);
        }
    }
    void diffuseMap() {
        cv::resize(equirect, coarse, cv::Size(8, 8), 0, 0, cv::INTER_AREA);
        cv::blur(coarse, coarse, cv::Size(2, 2));
        cv::resize(coarse, diffuse, cv::Size(64, 32), 0, 0, cv::INTER_LINEAR);
    }
    void specular() {
        levels[0] = equirect;
        for (int k = 1; k < kLevels; ++k) {
            const int w = std::max(1, width >> k), h = std::max(1, height >> k);
            cv::resize(equirect, levels[static_cast<std::size_t>(k)], cv::Size(w, h), 0, 0, cv::INTER_AREA);
            const double roughness = double(k) / (kLevels - 1);
            // The lobe's angular width is about alpha radians; in texels of this level.
            const double sigma = std::max(0.5, roughness * roughness * w / (2.0 * std::numbers::pi));
            cv::GaussianBlur(levels[static_cast<std::size_t>(k)], levels[static_cast<std::size_t>(k)], cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
        }
    }
};

struct OneThread {
    int threads = cv::getNumThreads();
    OneThread() { cv::setNumThreads(1); }
    ~OneThread() { cv::setNumThreads(threads); }
};

void OpenCvUpdate(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        pipeline.camera();
        pipeline.sh();
        pipeline.diffuseMap();
        pipeline.specular();
        benchmark::DoNotOptimize(pipeline.levels.back().data);
    }
}
BENCHMARK(OpenCvUpdate)->Arg(256)->Arg(64)->Arg(32)->Arg(16)->Unit(benchmark::kMillisecond);

void OpenCvStageCamera(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(256);
    for (auto _ : state) {
        pipeline.camera();
        benchmark::DoNotOptimize(pipeline.dual.data);
    }
}
BENCHMARK(OpenCvStageCamera)->Unit(benchmark::kMillisecond);

void OpenCvStageSh9(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(256);
    pipeline.camera();
    for (auto _ : state) {
        pipeline.sh();
        benchmark::DoNotOptimize(pipeline.sh9);
    }
}
BENCHMARK(OpenCvStageSh9)->Unit(benchmark::kMillisecond);

void OpenCvStageDiffuse(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(256);
    pipeline.camera();
    for (auto _ : state) {
        pipeline.diffuseMap();
        benchmark::DoNotOptimize(pipeline.diffuse.data);
    }
}
BENCHMARK(OpenCvStageDiffuse)->Unit(benchmark::kMillisecond);

void OpenCvStageSpecular(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(256);
    pipeline.camera();
    for (auto _ : state) {
        pipeline.specular();
        benchmark::DoNotOptimize(pipeline.levels.back().data);
    }
}
BENCHMARK(OpenCvStageSpecular)->Unit(benchmark::kMillisecond);

// Keeps each benchmark's least CPU time per iteration over its repetitions (the run least disturbed by other work
// on a shared machine), so that the ratios can be printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.run_type == Run::RT_Iteration && run.iterations > 0) {
                const std::string name = run.run_name.str();
                const double time = run.GetAdjustedCPUTime();
                const auto known = times_.find(name);
                if (known == times_.end() || time < known->second) times_[name] = time;
            }
        }
        ConsoleReporter::ReportRuns(runs);
    }
    void printRatios() const {
        std::printf("\nOpenCV / Glint, least CPU time per update on one thread over the repetitions:\n");
        for (const auto& [name, glint] : times_) {
            if (name.rfind("Glint", 0) != 0) continue;
            const auto other = times_.find("OpenCv" + name.substr(5));
            if (other == times_.end() || !(glint > 0.0)) continue;
            std::printf("  %-22s Glint %8.3f ms  OpenCV %8.3f ms  %6.1fx\n", name.substr(5).c_str(), glint, other->second,
                        other->second / glint);
        }
    }

private:
    std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
    // Large buffers (OpenCV's per-call Mats) come from the heap and stay mapped: without this, whether glibc maps
    // and unmaps them per call depends on what ran before, and the OpenCV pipeline measured 10 or 57 ms for the
    // same camera stage. This is the faster, steadier state for both sides.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    // Five repetitions unless the command line says otherwise; the ratios use the least time of each.
    std::vector<char*> arguments(argv, argv + argc);
    std::string repetitions = "--benchmark_repetitions=5";
    arguments.insert(arguments.begin() + 1, repetitions.data());
    int count = static_cast<int>(arguments.size());
    benchmark::Initialize(&count, arguments.data());
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios();
    benchmark::Shutdown();
    return 0;
}
