// One environment update of the camera pipeline beside a plain OpenCV pipeline in the same run: front 2
// exposures + back 1 at 640x480 -> HDR -> equirect 256x128 and dual map 256x128. Ratio: OpenCV time / Glint time
// (docs/capture.md lists the measured numbers).
#include "camera/camera_pipeline.h"
#include "camera/dual_hemisphere.h"
#include "capture/virtual_rig.h"
#include "lighting/equirect.h"

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <cstdio>
#include <cstdlib>

namespace {

using namespace glint;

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

void GlintEnvironmentUpdate(benchmark::State& state) {
    auto pipeline = camera::CameraPipeline::build(fixture().settings);
    RadianceImage equirect(256, 128), dual(256, 128);
    for (auto _ : state) {
        auto stats = pipeline.value().process(fixture().frames, equirect.view(), dual.view());
        benchmark::DoNotOptimize(stats);
        benchmark::DoNotOptimize(equirect.data());
    }
}
BENCHMARK(GlintEnvironmentUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();

// Plain OpenCV: cv::MergeDebevec with the same sRGB response for the front pair, a LUT for the back frame,
// cv::remap with maps built once (the same mirror-fill taps) and a per-texel blend for the band.
void OpenCvEnvironmentUpdate(benchmark::State& state) {
    const Fixture& f = fixture();
    const auto wrap = [](const camera::RawFrame& frame) {
        return cv::Mat(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.bytes.data()));
    };
    cv::Mat response(256, 1, CV_32FC3);
    const camera::InverseResponse srgb = camera::InverseResponse::srgb();
    for (int z = 0; z < 256; ++z) response.at<cv::Vec3f>(z) = cv::Vec3f(srgb.linear(0, z), srgb.linear(1, z), srgb.linear(2, z));
    cv::Mat lut(1, 256, CV_32FC3);
    for (int z = 0; z < 256; ++z) lut.at<cv::Vec3f>(z) = response.at<cv::Vec3f>(z) * float(1.0 / f.frames.back[0].exposureSeconds);
    // Remap tables: front and back pixel coordinates per equirect texel, the front weight, and the dual map's.
    cv::Mat frontX(128, 256, CV_32F), frontY(128, 256, CV_32F), backX(128, 256, CV_32F), backY(128, 256, CV_32F), weight(128, 256, CV_32FC3);
    cv::Mat dualX(128, 256, CV_32F), dualY(128, 256, CV_32F);
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 256; ++x) {
            const glm::vec3 d = equirect::directionFromUv({(float(x) + 0.5f) / 256.0f, (float(y) + 0.5f) / 128.0f});
            const camera::CameraTap ft = camera::cameraTap(f.settings.rig.front, camera::FillMethod::Mirror, d);
            const camera::CameraTap bt = camera::cameraTap(*f.settings.rig.back, camera::FillMethod::Mirror, d);
            frontX.at<float>(y, x) = ft.x - 0.5f, frontY.at<float>(y, x) = ft.y - 0.5f;
            backX.at<float>(y, x) = bt.x - 0.5f, backY.at<float>(y, x) = bt.y - 0.5f;
            const float w = dual::frontWeight(d);
            weight.at<cv::Vec3f>(y, x) = cv::Vec3f(w, w, w);
            const glm::vec3 dd = dual::texelDirection(x, y, 256, 128);
            const camera::CameraTap t = camera::cameraTap(x < 128 ? f.settings.rig.front : *f.settings.rig.back, camera::FillMethod::Mirror, dd);
            dualX.at<float>(y, x) = t.x - 0.5f + (x < 128 ? 0.0f : 640.0f), dualY.at<float>(y, x) = t.y - 0.5f;
        }
    auto merge = cv::createMergeDebevec();
    const std::vector<float> times{float(f.frames.front[0].exposureSeconds), float(f.frames.front[1].exposureSeconds)};
    cv::Mat front, back, equirect, dual, both, frontMap, backMap, ones(128, 256, CV_32FC3, cv::Scalar::all(1.0));
    for (auto _ : state) {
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
        benchmark::DoNotOptimize(equirect.data);
        benchmark::DoNotOptimize(dual.data);
    }
}
BENCHMARK(OpenCvEnvironmentUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with OpenCV on one thread, as Glint's pipeline runs (its CPU time is otherwise spread over a pool).
void OpenCvEnvironmentUpdateOneThread(benchmark::State& state) {
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    OpenCvEnvironmentUpdate(state);
    cv::setNumThreads(threads);
}
BENCHMARK(OpenCvEnvironmentUpdateOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
