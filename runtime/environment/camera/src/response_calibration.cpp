#include "camera/response_calibration.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace glint::camera {
namespace {

double calibrationWeight(int code) { return std::min(code, 255 - code) + 1.0; }

unsigned char channelOf(const Rgba8& pixel, int channel) { return channel == 0 ? pixel.r : channel == 1 ? pixel.g : pixel.b; }

}  // namespace

Result<InverseResponse> calibrateResponse(std::span<const CalibrationExposure> bracket, const CalibrationSettings& settings) {
    const int exposureCount = static_cast<int>(bracket.size());
    if (exposureCount < 2) return Error{"response calibration needs a bracket of at least two exposures, got " + std::to_string(exposureCount)};
    const int width = bracket[0].frame.width();
    const int height = bracket[0].frame.height();
    if (width <= 0 || height <= 0) return Error{"response calibration: empty frame"};
    for (int j = 0; j < exposureCount; ++j) {
        const CalibrationExposure& exposure = bracket[static_cast<std::size_t>(j)];
        if (exposure.frame.width() != width || exposure.frame.height() != height) {
            return Error{"response calibration: exposure " + std::to_string(j) + " differs in size from exposure 0"};
        }
        if (!std::isfinite(exposure.exposureSeconds) || exposure.exposureSeconds <= 0.0) {
            return Error{"response calibration: exposure " + std::to_string(j) + " has time " + std::to_string(exposure.exposureSeconds)};
        }
        for (int k = 0; k < j; ++k) {
            if (bracket[static_cast<std::size_t>(k)].exposureSeconds == exposure.exposureSeconds) {
                return Error{"response calibration: exposures " + std::to_string(k) + " and " + std::to_string(j) + " have the same time"};
            }
        }
    }
    if (settings.samples < 16 || settings.samples > 4096) return Error{"response calibration: samples must be within 16..4096"};
    if (!(settings.smoothness > 0.0)) return Error{"response calibration: smoothness must be positive"};

    // The middle exposure by time picks the samples: its codes, sorted, taken at evenly spaced ranks, so every
    // part of the curve has data (Debevec & Malik pick by hand; a grid over-samples the dominant tones).
    std::vector<int> byTime(static_cast<std::size_t>(exposureCount));
    for (int j = 0; j < exposureCount; ++j) byTime[static_cast<std::size_t>(j)] = j;
    std::sort(byTime.begin(), byTime.end(), [&](int a, int b) {
        return bracket[static_cast<std::size_t>(a)].exposureSeconds < bracket[static_cast<std::size_t>(b)].exposureSeconds;
    });
    const ImageView<const Rgba8> middle = bracket[static_cast<std::size_t>(byTime[static_cast<std::size_t>(exposureCount / 2)])].frame;

    std::vector<float> curve(3 * kCodes);
    try {
        for (int channel = 0; channel < 3; ++channel) {
            // Candidate pixels on a grid, sorted by the middle exposure's code; distinct codes first.
            std::vector<std::pair<int, int>> candidates;  // (code, pixel index)
            const int step = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(width) * height / (8.0 * settings.samples))));
            for (int y = step / 2; y < height; y += step) {
                for (int x = step / 2; x < width; x += step) candidates.emplace_back(channelOf(middle.at(x, y), channel), y * width + x);
            }
            std::sort(candidates.begin(), candidates.end());
            const int sampleCount = std::min<int>(settings.samples, static_cast<int>(candidates.size()));
            std::vector<int> pixels;
            pixels.reserve(static_cast<std::size_t>(sampleCount));
            for (int i = 0; i < sampleCount; ++i) {
                const std::size_t rank = static_cast<std::size_t>((static_cast<double>(i) + 0.5) * static_cast<double>(candidates.size()) / sampleCount);
                pixels.push_back(candidates[std::min(rank, candidates.size() - 1)].second);
            }

            const int unknowns = kCodes + sampleCount;
            const int equations = sampleCount * exposureCount + 1 + (kCodes - 2);
            cv::Mat a = cv::Mat::zeros(equations, unknowns, CV_64F);
            cv::Mat b = cv::Mat::zeros(equations, 1, CV_64F);
            int row = 0;
            for (int i = 0; i < sampleCount; ++i) {
                const int pixel = pixels[static_cast<std::size_t>(i)];
                for (int j = 0; j < exposureCount; ++j) {
                    const CalibrationExposure& exposure = bracket[static_cast<std::size_t>(j)];
                    const int code = channelOf(exposure.frame.at(pixel % width, pixel / width), channel);
                    const double w = calibrationWeight(code);
                    a.at<double>(row, code) = w;
                    a.at<double>(row, kCodes + i) = -w;
                    b.at<double>(row, 0) = w * std::log(exposure.exposureSeconds);
                    ++row;
                }
            }
            a.at<double>(row++, 128) = 1.0;  // fixes the curve's offset: g(128) = 0
            const double lambda = settings.smoothness;
            for (int z = 1; z < kCodes - 1; ++z) {
                const double w = calibrationWeight(z);
                a.at<double>(row, z - 1) = lambda * w;
                a.at<double>(row, z) = -2.0 * lambda * w;
                a.at<double>(row, z + 1) = lambda * w;
                ++row;
            }
            cv::Mat solution;
            if (!cv::solve(a, b, solution, cv::DECOMP_QR)) return Error{"response calibration: the least-squares system is singular"};
            // Make the curve non-decreasing (noise can bend the poorly constrained ends), then exponentiate.
            double running = -1e300;
            for (int z = 0; z < kCodes; ++z) {
                running = std::max(running, solution.at<double>(z, 0));
                curve[static_cast<std::size_t>(channel) * kCodes + static_cast<std::size_t>(z)] = static_cast<float>(std::exp(running));
            }
        }
    } catch (const cv::Exception& exception) {
        return Error{"response calibration failed", Error{exception.what()}};
    }
    return InverseResponse::fromTable(curve, "debevec-malik");
}

}  // namespace glint::camera
