#include "camera/hdr_merge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

namespace glint::camera {
namespace {

constexpr float hatWeight(int code) { return static_cast<float>(std::min(code, 255 - code)); }

int maxCode(const Rgba8& pixel) { return std::max({pixel.r, pixel.g, pixel.b}); }



Result<void> checkTimes(std::size_t count, const auto& exposureSeconds) {
    if (count == 0) return Error{"HDR merge needs at least one exposure"};
    if (count > kMaxExposures) {
        return Error{"HDR merge takes at most " + std::to_string(kMaxExposures) + " exposures, got " + std::to_string(count)};
    }
    for (std::size_t i = 0; i < count; ++i) {
        const double seconds = exposureSeconds(i);
        if (!std::isfinite(seconds) || seconds <= 0.0) {
            return Error{"exposure " + std::to_string(i) + " has exposure time " + std::to_string(seconds) + " s"};
        }
    }
    return {};
}

// Per exposure, shortest first: the hat weight times the exposure time, and that times f^-1(Z) / t, per code. The
// hat says how well exposed a code is; the time says how much the exposure's noise is amplified when divided back
// out (a short exposure's dark codes are 1/t noisier).
struct MergeTables {
    std::size_t count = 0;
    std::array<std::size_t, kMaxExposures> order{};
    // Filled for the first `count` exposures only (not zeroed: 74 KiB for eight, and an update merges a grid of a
    // few ten thousand pixels).
    std::array<std::array<float, kCodes>, kMaxExposures> weight;
    std::array<std::array<std::array<float, kCodes>, 3>, kMaxExposures> weightedRadiance;
    std::array<std::array<std::array<float, kCodes>, 3>, kMaxExposures> radiance;  // f^-1(Z) / t, for the fallbacks
    int clipCode = 256;

    MergeTables(std::size_t exposures, const auto& exposureSeconds, const InverseResponse& response, const MergeSettings& settings)
        : count(exposures), clipCode(settings.clipCode) {
        std::iota(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), std::size_t{0});
        std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count),
                  [&](std::size_t a, std::size_t b) { return exposureSeconds(a) < exposureSeconds(b); });
        for (std::size_t k = 0; k < count; ++k) {
            const double seconds = exposureSeconds(order[k]);
            const float inverseTime = static_cast<float>(1.0 / seconds);
            const float time = static_cast<float>(seconds / exposureSeconds(order[count - 1]));
            for (int code = 0; code < kCodes; ++code) {
                const auto z = static_cast<std::size_t>(code);
                weight[k][z] = hatWeight(code) * time;
                for (std::size_t c = 0; c < 3; ++c) {
                    radiance[k][c][z] = response.linear(static_cast<int>(c), code) * inverseTime;
                    weightedRadiance[k][c][z] = weight[k][z] * radiance[k][c][z];
                }
            }
        }
    }

    // Merges `pixels` pixels; rows[k] holds the codes of the k-th shortest exposure.
    void merge(const std::array<const Rgba8*, kMaxExposures>& rows, std::size_t pixels, MergeStats& stats, glm::vec3* out) const {
        stats.pixels += pixels;
        if (count == 1) {
            // One exposure: the weighted mean and both fallbacks are f^-1(Z) / t itself, a lookup per channel.
            for (std::size_t x = 0; x < pixels; ++x) {
                const Rgba8 pixel = rows[0][x];
                if (maxCode(pixel) >= clipCode) ++stats.overExposedInAll;
                out[x] = {radiance[0][0][pixel.r], radiance[0][1][pixel.g], radiance[0][2][pixel.b]};
            }
            return;
        }
        // The three channels in the lanes of one vector, so that a pixel costs one division instead of three:
        // each lane sees the additions and the division of the scalar formula, in the same order.
        using Lanes = float __attribute__((vector_size(16)));
        for (std::size_t x = 0; x < pixels; ++x) {
            Lanes sum{}, weightSum{};
            for (std::size_t k = 0; k < count; ++k) {
                const Rgba8 pixel = rows[k][x];
                // Rejection (seed 4.4): a longer exposure that reaches the clip code anywhere is not credible.
                if (k > 0 && maxCode(pixel) >= clipCode) {
                    ++stats.rejectedOverExposed;
                    continue;
                }
                sum += Lanes{weightedRadiance[k][0][pixel.r], weightedRadiance[k][1][pixel.g], weightedRadiance[k][2][pixel.b], 0.0f};
                weightSum += Lanes{weight[k][pixel.r], weight[k][pixel.g], weight[k][pixel.b], 1.0f};
            }
            const Rgba8 shortest = rows[0][x];
            if (maxCode(shortest) >= clipCode) ++stats.overExposedInAll;
            const Lanes mean = sum / weightSum;
            glm::vec3 value(mean[0], mean[1], mean[2]);
            if (!(weightSum[0] > 0.0f && weightSum[1] > 0.0f && weightSum[2] > 0.0f)) {
                const Rgba8 longest = rows[count - 1][x];
                const unsigned char shortCodes[3] = {shortest.r, shortest.g, shortest.b};
                const unsigned char longCodes[3] = {longest.r, longest.g, longest.b};
                for (std::size_t c = 0; c < 3; ++c) {
                    if (weightSum[static_cast<int>(c)] > 0.0f) continue;
                    value[static_cast<glm::length_t>(c)] = shortCodes[c] >= 128 ? radiance[0][c][shortCodes[c]]
                                                                                : radiance[count - 1][c][longCodes[c]];
                }
            }
            out[x] = value;
        }
    }
};

}  // namespace

Result<MergeStats> mergeExposures(std::span<const Exposure> exposures, const InverseResponse& response,
                                  const MergeSettings& settings, MutableRadianceView out) {
    const auto seconds = [&](std::size_t i) { return exposures[i].exposureSeconds; };
    if (Result<void> valid = checkTimes(exposures.size(), seconds); !valid) return valid.failure();
    for (std::size_t i = 0; i < exposures.size(); ++i) {
        const Exposure& exposure = exposures[i];
        if (exposure.frame.width() != out.width() || exposure.frame.height() != out.height()) {
            return Error{"exposure " + std::to_string(i) + " is " + std::to_string(exposure.frame.width()) + "x" +
                         std::to_string(exposure.frame.height()) + ", the merge output is " +
                         std::to_string(out.width()) + "x" + std::to_string(out.height())};
        }
    }
    const MergeTables tables(exposures.size(), seconds, response, settings);
    MergeStats stats;
    std::array<const Rgba8*, kMaxExposures> rows{};
    for (int y = 0; y < out.height(); ++y) {
        for (std::size_t k = 0; k < tables.count; ++k) rows[k] = exposures[tables.order[k]].frame.row(y);
        tables.merge(rows, static_cast<std::size_t>(out.width()), stats, out.row(y));
    }
    return stats;
}

float brightestWellExposed(double longestExposureSeconds, const InverseResponse& response, const MergeSettings& settings) {
    const int code = std::clamp(settings.clipCode - 1, 1, kCodes - 1);
    float brightest = 0.0f;
    for (int channel = 0; channel < 3; ++channel) brightest = std::max(brightest, response.linear(channel, code));
    return static_cast<float>(brightest / longestExposureSeconds);
}

namespace {

// The highlight mapping of a value already scaled so that wellExposedWhite is the brightest well-exposed one.
float mapHighlight(float scaled, const RadianceScale& scale) {
    const float white = scale.wellExposedWhite;
    if (scaled <= white || scale.highlights == RadianceScale::Highlights::Keep) return scaled;
    if (scale.highlights == RadianceScale::Highlights::Clip) return std::min(scaled, scale.ceiling);
    const float headroom = scale.ceiling - white;
    if (headroom <= 0.0f) return white;
    return white + headroom * (1.0f - std::exp(-(scaled - white) / headroom));
}

}  // namespace

float scaleValue(float radiance, float brightest, const RadianceScale& scale) {
    return mapHighlight(radiance * (scale.wellExposedWhite / brightest), scale);
}

void scaleRadiance(std::span<glm::vec3> values, float brightest, const RadianceScale& scale) {
    const float factor = scale.wellExposedWhite / brightest;
    const float white = scale.wellExposedWhite;
    // Channel by channel over the floats, so that the scaling vectorises: the mapping leaves every value up to
    // white as it is, so mapping only the channels above it is mapping the whole pixel. Only highlights (a lamp's
    // few pixels) need it; a block of 64 floats is checked at once.
    float* floats = &values.data()->x;
    const std::size_t count = 3 * values.size();
    constexpr std::size_t kBlock = 64;
    for (std::size_t start = 0; start < count; start += kBlock) {
        const std::size_t end = std::min(count, start + kBlock);
        int highlight = 0;  // an int, so that the loop vectorises as an OR of comparisons
        for (std::size_t i = start; i < end; ++i) {
            floats[i] *= factor;
            highlight |= floats[i] > white ? 1 : 0;
        }
        if (highlight == 0) continue;
        for (std::size_t i = start; i < end; ++i) floats[i] = mapHighlight(floats[i], scale);
    }
}

}  // namespace glint::camera
