// One environment update as the lighting issue defines it, beside the same pipeline written plainly with OpenCV in
// the same run: front 2 exposures + back 1 at 640x480 -> HDR -> equirect and dual maps -> SH9 + diffuse map +
// 5 specular levels. Both run on one thread. The OpenCV pipeline runs twice: on full frames (what a user would
// write; the ratio to it is Glint's design, which decodes and merges only the pixels the maps resolve) and on
// the same samples as Glint (the ratio to it is Glint's implementation). Then each stage alone, and the whole
// update at the map sizes the seed compares. After the table the run prints the ratios, the pixels each side
// merges, Glint's allocations per update and how far the baselines' maps are from Glint's; bench/README.md
// lists the numbers. --allocator=default leaves glibc's allocator as it is (the default is --allocator=heap);
// --noiseless-rig takes the frames without noise.
#include "allocation_count.h"
#include "camera/camera_pipeline.h"
#include "camera/dual_hemisphere.h"
#include "capture/src/virtual_rig.h"
#include "lighting/diffuse_map.h"
#include "lighting/environment_baker.h"
#include "lighting/equirect.h"
#include "lighting/point_lights.h"
#include "lighting/src/sh9.h"
#include "lighting/src/specular_chain.h"

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <malloc.h>

#include <algorithm>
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

// --noiseless-rig: frames without the virtual rig's read and shot noise, to see what of the baselines'
// disagreement with Glint's maps is the merge's weighting of noise.
bool noiselessRig = false;

struct Fixture {
    camera::RigFrames frames;
    camera::PipelineSettings settings;
    Fixture() {
        capture::VirtualRigSettings rig;
        rig.probePath = std::string(GLINT_SOURCE_DIR) + "/assets/probes/studio_small_03_256.hdr";
        rig.width = 640;
        rig.height = 480;
        rig.supersample = 1;
        if (noiselessRig) rig.readNoise = 0.0, rig.fullWellElectrons = 0.0;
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
    EquirectSpectrum spectrum;  // of the map without its lights (the map itself when it has none, as here)
    PointLights lights;
    Glint256() {
        auto pipeline = camera::CameraPipeline::build(settingsFor(256));
        (void)pipeline.value().process(fixture().frames, equirect.view(), dual.view());
        lights = takePointLights(equirect.view());
        RadianceImage residual = equirect;
        equirect::resampleWithout(equirect.view(), lights.texels, residual.view());
        computeSpectrum(residual.view(), spectrum);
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

// The bake's search for bright texels (point_lights.h). A camera map's radiance is compressed to at most 1.5, so
// it ends after one pass over the map, with no lights.
void GlintStageBrightTexels(benchmark::State& state) {
    for (auto _ : state) {
        PointLights lights = takePointLights(glint256().equirect.view());
        benchmark::DoNotOptimize(lights.lights.data());
    }
    state.counters["lights"] = static_cast<double>(glint256().lights.lights.size());
}
BENCHMARK(GlintStageBrightTexels)->Unit(benchmark::kMillisecond);

void GlintStageSh9(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(projectSh9(glint256().spectrum, glint256().lights));
}
BENCHMARK(GlintStageSh9)->Unit(benchmark::kMillisecond);

void GlintStageDiffuse(benchmark::State& state) {
    RadianceImage diffuse(64, 32);
    for (auto _ : state) {
        convolveDiffuse(glint256().spectrum, glint256().lights, diffuse.view());
        benchmark::DoNotOptimize(diffuse.data());
    }
}
BENCHMARK(GlintStageDiffuse)->Unit(benchmark::kMillisecond);

void GlintStageSpecular(benchmark::State& state) {
    for (auto _ : state) {
        std::vector<RadianceImage> chain = buildSpecularChain(glint256().equirect.view(), glint256().spectrum, glint256().lights, kLevels);
        benchmark::DoNotOptimize(chain.data());
    }
}
BENCHMARK(GlintStageSpecular)->Unit(benchmark::kMillisecond);

// ---- OpenCV ---------------------------------------------------------------------------------------------------

// The plain pipeline, in two samplings of the frames:
//  - full frames (the design baseline: what a user would write, merging every pixel of every frame whatever
//    the map size; Glint's design samples only what the maps resolve);
//  - the same samples as Glint (the implementation baseline): each frame first reduced to the camera's grid,
//    every stride-th pixel (samplingStride; pixel s i + s/2, picked by cv::remap).
// Then cv::MergeDebevec with the same sRGB response for the front pair (its zero code raised to half of code 1's
// value, since it takes the log), a LUT for the back frame, the radiance scale of hdr_merge.h written with cv
// operations (on the grid like Glint's; on the maps for full frames, the cheaper place there), cv::remap with maps
// built once (the same mirror-fill taps) and a per-texel blend for the band; then SH9 as dot products of the map
// with precomputed basis maps (Y_lm dOmega per texel), the seed's diffuse (resize to 8x8, 2x2 box blur, resize up)
// and per specular level a cv::resize to the level's size and a cv::GaussianBlur whose width follows the GGX alpha.
enum class Sampling { FullFrames, SameSamples };

struct OpenCvPipeline {
    int width, height, frontStride = 1, backStride = 1;
    bool sampled;
    float brightest;
    cv::Mat frontPick, backPick;  // same samples: the grid's pixel positions in the frame
    cv::Mat response, lut, frontX, frontY, backX, backY, weight, dualFrontX, dualFrontY, dualBackX, dualBackY, ones;
    cv::Mat shBasis[9];  // per texel Y_lm dOmega
    cv::Ptr<cv::MergeDebevec> merge = cv::createMergeDebevec();
    std::vector<float> times;
    std::vector<cv::Mat> grids = std::vector<cv::Mat>(2);
    cv::Mat backGrid, front, back, frontMap, backMap, equirect, dual, coarse, diffuse, over, falloff;
    std::vector<cv::Mat> levels = std::vector<cv::Mat>(kLevels);

    OpenCvPipeline(int mapWidth, Sampling sampling)
        : width(mapWidth), height(mapWidth / 2), sampled(sampling == Sampling::SameSamples) {
        const Fixture& f = fixture();
        const camera::CameraModel& frontCamera = f.settings.rig.front;
        const camera::CameraModel& backCamera = *f.settings.rig.back;
        // The grid's pixels as cv::remap picks them (cv::INTER_NEAREST_EXACT would take pixel s i + (s - 1) / 2).
        const auto picks = [](const camera::CameraModel& camera, int stride) {
            cv::Mat pick(camera.height() / stride, camera.width() / stride, CV_16SC2);
            for (int y = 0; y < pick.rows; ++y) {
                for (int x = 0; x < pick.cols; ++x) pick.at<cv::Vec2s>(y, x) = cv::Vec2s(short(stride * x + stride / 2), short(stride * y + stride / 2));
            }
            return pick;
        };
        if (sampled) {
            frontStride = camera::samplingStride(frontCamera, width, height);
            backStride = camera::samplingStride(backCamera, width, height);
            frontPick = picks(frontCamera, frontStride);
            backPick = picks(backCamera, backStride);
        }
        response = cv::Mat(256, 1, CV_32FC3);
        const camera::InverseResponse srgb = camera::InverseResponse::srgb();
        for (int z = 0; z < 256; ++z) response.at<cv::Vec3f>(z) = cv::Vec3f(srgb.linear(0, z), srgb.linear(1, z), srgb.linear(2, z));
        response.at<cv::Vec3f>(0) = 0.5f * response.at<cv::Vec3f>(1);
        lut = cv::Mat(1, 256, CV_32FC3);
        for (int z = 0; z < 256; ++z) lut.at<cv::Vec3f>(z) = response.at<cv::Vec3f>(z) * float(1.0 / f.frames.back[0].exposureSeconds);
        times = {float(f.frames.front[0].exposureSeconds), float(f.frames.front[1].exposureSeconds)};
        const double longest = std::max({f.frames.front[0].exposureSeconds, f.frames.front[1].exposureSeconds, f.frames.back[0].exposureSeconds});
        brightest = camera::brightestWellExposed(longest, srgb, camera::MergeSettings{});

        // A tap in frame pixels -> cv::remap's coordinates on a stride grid (grid pixel i is frame pixel s i + s/2;
        // cv::remap puts pixel centres at whole numbers).
        const auto onGrid = [](float pixel, int stride) { return (pixel - float(stride / 2) - 0.5f) / float(stride); };
        for (cv::Mat* map : {&frontX, &frontY, &backX, &backY}) map->create(height, width, CV_32F);
        for (cv::Mat* map : {&dualFrontX, &dualFrontY, &dualBackX, &dualBackY}) map->create(height, height, CV_32F);
        weight.create(height, width, CV_32FC3);
        for (cv::Mat& basis : shBasis) basis.create(height, width, CV_32F);
        for (int y = 0; y < height; ++y) {
            const float solidAngle = static_cast<float>(equirect::texelSolidAngle(y, width, height));
            for (int x = 0; x < width; ++x) {
                const glm::vec3 d = equirect::directionFromUv({(float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height)});
                const camera::CameraTap ft = camera::cameraTap(frontCamera, camera::FillMethod::Mirror, d);
                const camera::CameraTap bt = camera::cameraTap(backCamera, camera::FillMethod::Mirror, d);
                frontX.at<float>(y, x) = onGrid(ft.x, frontStride), frontY.at<float>(y, x) = onGrid(ft.y, frontStride);
                backX.at<float>(y, x) = onGrid(bt.x, backStride), backY.at<float>(y, x) = onGrid(bt.y, backStride);
                const float w = dual::frontWeight(d);
                weight.at<cv::Vec3f>(y, x) = cv::Vec3f(w, w, w);
                const std::array<float, 9> basis = sh9Basis(d);
                for (int i = 0; i < 9; ++i) shBasis[i].at<float>(y, x) = basis[static_cast<std::size_t>(i)] * solidAngle;
            }
        }
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < height; ++x) {
                const camera::CameraTap ft = camera::cameraTap(frontCamera, camera::FillMethod::Mirror, dual::texelDirection(x, y, 2 * height, height));
                const camera::CameraTap bt = camera::cameraTap(backCamera, camera::FillMethod::Mirror, dual::texelDirection(x + height, y, 2 * height, height));
                dualFrontX.at<float>(y, x) = onGrid(ft.x, frontStride), dualFrontY.at<float>(y, x) = onGrid(ft.y, frontStride);
                dualBackX.at<float>(y, x) = onGrid(bt.x, backStride), dualBackY.at<float>(y, x) = onGrid(bt.y, backStride);
            }
        }
        ones = cv::Mat(height, width, CV_32FC3, cv::Scalar::all(1.0));
        dual.create(height, 2 * height, CV_32FC3);
    }

    // hdr_merge.h's radiance scale (wellExposedWhite 1, ceiling 1.5, highlights compressed), in place.
    void scale(cv::Mat& radiance) {
        constexpr double kHeadroom = 0.5;
        radiance *= 1.0 / brightest;
        cv::max(radiance - cv::Scalar::all(1.0), 0.0, over);
        cv::exp(over * (-1.0 / kHeadroom), falloff);
        radiance = cv::min(radiance, 1.0) + (cv::Scalar::all(1.0) - falloff) * kHeadroom;
    }

    void camera() {
        const Fixture& f = fixture();
        const auto wrap = [](const camera::RawFrame& frame) {
            return cv::Mat(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.bytes.data()));
        };
        const auto reduce = [](const cv::Mat& frame, const cv::Mat& pick, cv::Mat& grid) {
            if (pick.empty()) grid = frame;
            else cv::remap(frame, grid, pick, cv::noArray(), cv::INTER_NEAREST);
        };
        for (std::size_t i = 0; i < 2; ++i) reduce(wrap(f.frames.front[i]), frontPick, grids[i]);
        merge->process(grids, front, times, response);
        reduce(wrap(f.frames.back[0]), backPick, backGrid);
        cv::LUT(backGrid, lut, back);
        if (sampled) scale(front), scale(back);
        cv::remap(front, frontMap, frontX, frontY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        cv::remap(back, backMap, backX, backY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        equirect = frontMap.mul(weight) + backMap.mul(ones - weight);
        cv::Mat left = dual(cv::Rect(0, 0, height, height)), right = dual(cv::Rect(height, 0, height, height));
        cv::remap(front, left, dualFrontX, dualFrontY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        cv::remap(back, right, dualBackX, dualBackY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        if (!sampled) scale(equirect), scale(dual);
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
    void update() {
        camera();
        sh();
        diffuseMap();
        specular();
    }
};

struct OneThread {
    int threads = cv::getNumThreads();
    OneThread() { cv::setNumThreads(1); }
    ~OneThread() { cv::setNumThreads(threads); }
};

void OpenCvUpdate(benchmark::State& state, Sampling sampling) {
    const OneThread one;
    OpenCvPipeline pipeline(static_cast<int>(state.range(0)), sampling);
    for (auto _ : state) {
        pipeline.update();
        benchmark::DoNotOptimize(pipeline.levels.back().data);
    }
}
BENCHMARK_CAPTURE(OpenCvUpdate, FullFrames, Sampling::FullFrames)->Arg(256)->Arg(64)->Arg(32)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(OpenCvUpdate, SameSamples, Sampling::SameSamples)->Arg(256)->Arg(64)->Arg(32)->Arg(16)->Unit(benchmark::kMillisecond);

void OpenCvStageCamera(benchmark::State& state, Sampling sampling) {
    const OneThread one;
    OpenCvPipeline pipeline(256, sampling);
    for (auto _ : state) {
        pipeline.camera();
        benchmark::DoNotOptimize(pipeline.dual.data);
    }
}
BENCHMARK_CAPTURE(OpenCvStageCamera, FullFrames, Sampling::FullFrames)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(OpenCvStageCamera, SameSamples, Sampling::SameSamples)->Unit(benchmark::kMillisecond);

// The stages after the camera read maps of the same size from either sampling.
void OpenCvStageSh9(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(256, Sampling::SameSamples);
    pipeline.camera();
    for (auto _ : state) {
        pipeline.sh();
        benchmark::DoNotOptimize(pipeline.sh9);
    }
}
BENCHMARK(OpenCvStageSh9)->Unit(benchmark::kMillisecond);

void OpenCvStageDiffuse(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(256, Sampling::SameSamples);
    pipeline.camera();
    for (auto _ : state) {
        pipeline.diffuseMap();
        benchmark::DoNotOptimize(pipeline.diffuse.data);
    }
}
BENCHMARK(OpenCvStageDiffuse)->Unit(benchmark::kMillisecond);

void OpenCvStageSpecular(benchmark::State& state) {
    const OneThread one;
    OpenCvPipeline pipeline(256, Sampling::SameSamples);
    pipeline.camera();
    for (auto _ : state) {
        pipeline.specular();
        benchmark::DoNotOptimize(pipeline.levels.back().data);
    }
}
BENCHMARK(OpenCvStageSpecular)->Unit(benchmark::kMillisecond);

// ---- What the run prints after the table -----------------------------------------------------------------------

// The pixels each side merges per update: Glint and the same-samples baseline the cameras' grids (both front
// exposures and the back frame on them), the full-frames baseline every pixel of every frame.
void printMergedPixels() {
    const Fixture& f = fixture();
    const camera::CameraModel& front = f.settings.rig.front;
    const camera::CameraModel& back = *f.settings.rig.back;
    std::printf("\nPixels merged per update (the front camera's from 2 exposures, the back camera's from 1):\n");
    for (int width : {256, 64, 32, 16}) {
        const camera::CameraGrid frontGrid = camera::CameraGrid::of(front, camera::samplingStride(front, width, width / 2));
        const camera::CameraGrid backGrid = camera::CameraGrid::of(back, camera::samplingStride(back, width, width / 2));
        std::printf("  %3dx%-3d maps  Glint and same samples: stride %d, %dx%d + stride %d, %dx%d = %6d  full frames: %dx%d + %dx%d = %d\n",
                    width, width / 2, frontGrid.stride, frontGrid.width, frontGrid.height, backGrid.stride, backGrid.width,
                    backGrid.height, frontGrid.width * frontGrid.height + backGrid.width * backGrid.height,
                    front.width(), front.height(), back.width(), back.height(),
                    front.width() * front.height() + back.width() * back.height());
    }
}

// The allocations of Glint's side per update (allocation_count.h).
void printGlintAllocations() {
    auto pipeline = camera::CameraPipeline::build(settingsFor(256));
    RadianceImage equirect(256, 128), dual(256, 128);
    // The first update sizes the camera's buffers, the first bake its per-thread spectrum and filter tables.
    (void)pipeline.value().process(fixture().frames, equirect.view(), dual.view());
    benchmark::DoNotOptimize(bakeEnvironment(equirect.view(), bakeFor(256), Orientation()));
    const auto count = [](auto work) {
        const bench::AllocationCount before = bench::allocationsSoFar();
        work();
        const bench::AllocationCount after = bench::allocationsSoFar();
        std::printf(" %zu allocations, %.1f KiB;", after.calls - before.calls, double(after.bytes - before.bytes) / 1024.0);
    };
    std::printf("\nGlint's allocations per 256x128 update: camera stage");
    count([&] { (void)pipeline.value().process(fixture().frames, equirect.view(), dual.view()); });
    std::printf(" bake (the maps it returns)");
    count([&] { benchmark::DoNotOptimize(bakeEnvironment(equirect.view(), bakeFor(256), Orientation())); });
    std::printf("\n");
}

// Over a region of a map's texels and channels: the mean |difference| and the difference of the means, both
// relative to the mean of Glint's (0 for equal maps).
struct Agreement {
    double meanDifference = 0.0;
    double bias = 0.0;
};
Agreement agreement(const cv::Mat& opencv, RadianceView glint, cv::Rect region) {
    double difference = 0.0, opencvSum = 0.0, glintSum = 0.0;
    for (int y = region.y; y < region.y + region.height; ++y) {
        for (int x = region.x; x < region.x + region.width; ++x) {
            const cv::Vec3f o = opencv.at<cv::Vec3f>(y, x);
            const glm::vec3 g = glint.row(y)[x];
            for (int c = 0; c < 3; ++c) {
                difference += std::abs(double(o[c]) - double(g[c]));
                opencvSum += double(o[c]);
                glintSum += double(g[c]);
            }
        }
    }
    return {difference / glintSum, opencvSum / glintSum - 1.0};
}
Agreement agreement(const cv::Mat& opencv, RadianceView glint) { return agreement(opencv, glint, {0, 0, glint.width(), glint.height()}); }

// The baselines' maps beside Glint's at 256x128: a baseline that computed something else would time nothing.
// The camera maps and SH9 are the same quantities: the dual map's back half, one exposure through the same
// response and scale, shows the geometry; its front half and the equirect map add the merge, whose weights differ
// (Debevec's hat without the exposure time, no rejection, a log-space mean). The diffuse and specular maps are not
// the same quantities (a blur is neither a cosine nor a GGX integral).
void printAgreement() {
    const OneThread one;
    const Glint256& glint = glint256();
    const EnvironmentMaps maps = bakeEnvironment(glint.equirect.view(), bakeFor(256), Orientation());
    std::printf("\nThe baselines' maps against Glint's at 256x128, mean |difference| (difference of the means) relative to Glint's "
                "mean;\nSH9: largest |difference| relative to L00:\n");
    const auto print = [](const char* name, Agreement a) { std::printf(" %s %.2f%% (%+.2f%%)", name, 100.0 * a.meanDifference, 100.0 * a.bias); };
    for (Sampling sampling : {Sampling::FullFrames, Sampling::SameSamples}) {
        OpenCvPipeline pipeline(256, sampling);
        pipeline.update();
        double sh9 = 0.0;
        for (int i = 0; i < 9; ++i) {
            for (int c = 0; c < 3; ++c) {
                const float coefficient = maps.sh9.coefficients[static_cast<std::size_t>(i)][c];
                const float l00 = maps.sh9.coefficients[0][c];
                sh9 = std::max(sh9, std::abs(pipeline.sh9[i][c] - double(coefficient)) / double(l00));
            }
        }
        std::printf("  %s:", sampling == Sampling::FullFrames ? "full frames " : "same samples");
        print("equirect", agreement(pipeline.equirect, glint.equirect.view()));
        print("dual front half", agreement(pipeline.dual, glint.dual.view(), {0, 0, 128, 128}));
        print("back half", agreement(pipeline.dual, glint.dual.view(), {128, 0, 128, 128}));
        std::printf(" SH9 %.2f%%\n               ", 100.0 * sh9);
        print("diffuse", agreement(pipeline.diffuse, maps.diffuse.view()));
        std::printf("; specular levels 1-4:");
        for (int k = 1; k < kLevels; ++k) {
            const auto level = static_cast<std::size_t>(k);
            print("", agreement(pipeline.levels[level], maps.specular[level].view()));
        }
        std::printf("\n");
    }
}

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
        std::printf("\nLeast CPU time per update on one thread over the repetitions; design = OpenCV on full frames / Glint,\n"
                    "implementation = OpenCV on the same samples / Glint:\n");
        for (int width : {256, 64, 32, 16}) {
            const std::string size = "/" + std::to_string(width);
            printRow("update " + std::to_string(width) + "x" + std::to_string(width / 2), "GlintUpdate" + size,
                     "OpenCvUpdate/FullFrames" + size, "OpenCvUpdate/SameSamples" + size);
        }
        printRow("camera stage 256x128", "GlintStageCamera", "OpenCvStageCamera/FullFrames", "OpenCvStageCamera/SameSamples");
        std::printf("  the stages after it read maps of one size from either baseline; Glint's start from the spectrum:\n");
        printRow("bright texels", "GlintStageBrightTexels", "", "");
        printRow("longitude spectrum", "GlintStageSpectrum", "", "");
        printRow("SH9", "GlintStageSh9", "OpenCvStageSh9", "OpenCvStageSh9");
        printRow("diffuse 64x32", "GlintStageDiffuse", "OpenCvStageDiffuse", "OpenCvStageDiffuse");
        printRow("specular levels 1-4", "GlintStageSpecular", "OpenCvStageSpecular", "OpenCvStageSpecular");
        const auto sum = [&](std::initializer_list<const char*> names) {
            double total = 0.0;
            for (const char* name : names) total += time(name);
            return total;
        };
        const double glint = sum({"GlintStageCamera", "GlintStageBrightTexels", "GlintStageSpectrum", "GlintStageSh9",
                                  "GlintStageDiffuse", "GlintStageSpecular"});
        const double after = sum({"OpenCvStageSh9", "OpenCvStageDiffuse", "OpenCvStageSpecular"});
        const double full = time("OpenCvStageCamera/FullFrames") + after, same = time("OpenCvStageCamera/SameSamples") + after;
        std::printf("  %-22s Glint %8.3f ms  full frames %8.3f ms %6.1fx  same samples %8.3f ms %6.1fx\n", "sum of the stages",
                    glint, full, full / glint, same, same / glint);
    }

private:
    double time(const std::string& name) const {
        const auto known = times_.find(name);
        return known == times_.end() ? 0.0 : known->second;
    }
    void printRow(const std::string& label, const std::string& glintName, const std::string& full, const std::string& same) const {
        const double glint = time(glintName);
        if (!(glint > 0.0)) return;
        std::printf("  %-22s Glint %8.3f ms", label.c_str(), glint);
        if (full.empty()) {
            std::printf("  (no baseline stage: counted in the sum)\n");
            return;
        }
        std::printf("  full frames %8.3f ms %6.1fx  same samples %8.3f ms %6.1fx\n", time(full), time(full) / glint, time(same),
                    time(same) / glint);
    }

    std::map<std::string, double> times_;
};

}  // namespace

// Besides Google Benchmark's flags: --allocator=heap (the default) or --allocator=default, and --noiseless-rig.
int main(int argc, char** argv) {
    std::vector<char*> arguments(argv, argv + argc);
    bool heap = true;
    for (auto it = arguments.begin() + 1; it != arguments.end();) {
        const std::string argument = *it;
        if (argument == "--noiseless-rig") {
            noiselessRig = true;
        } else if (argument.rfind("--allocator=", 0) == 0) {
            if (argument != "--allocator=heap" && argument != "--allocator=default") {
                std::fprintf(stderr, "update_bench: %s: use --allocator=heap or --allocator=default\n", argument.c_str());
                return 2;
            }
            heap = argument == "--allocator=heap";
        } else {
            ++it;
            continue;
        }
        it = arguments.erase(it);
    }
    // heap: large buffers (OpenCV's per-call Mats) come from the heap and stay mapped, the steady state of a
    // long-running process whose allocator has settled. default: glibc decides, and whether it maps and unmaps
    // the per-call buffers on every call depends on what the process freed before (the OpenCV camera stage
    // measured 10 or 57 ms for the same work). Glint's camera stage allocates nothing per update either way.
    if (heap) {
        mallopt(M_MMAP_THRESHOLD, 256 << 20);
        mallopt(M_TRIM_THRESHOLD, 512 << 20);
    }
    std::printf("allocator: %s; rig: %s\n", heap ? "heap (mallopt: large buffers stay on the heap)" : "glibc's default",
                noiselessRig ? "without noise" : "with read and shot noise");
    // Five repetitions unless the command line says otherwise; the ratios use the least time of each.
    std::string repetitions = "--benchmark_repetitions=5";
    arguments.insert(arguments.begin() + 1, repetitions.data());
    int count = static_cast<int>(arguments.size());
    benchmark::Initialize(&count, arguments.data());
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios();
    printMergedPixels();
    printGlintAllocations();
    printAgreement();
    benchmark::Shutdown();
    return 0;
}
