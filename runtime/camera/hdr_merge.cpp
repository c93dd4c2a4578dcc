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



Result<bool> checkTimes(std::size_t count, const auto& exposureSeconds) {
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
    return true;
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
        for (std::size_t x = 0; x < pixels; ++x) {
            float sum[3] = {0.0f, 0.0f, 0.0f};
            float weightSum[3] = {0.0f, 0.0f, 0.0f};
            for (std::size_t k = 0; k < count; ++k) {
                const Rgba8 pixel = rows[k][x];
                // Rejection (seed 4.4): a longer exposure that reaches the clip code anywhere is not credible.
                if (k > 0 && maxCode(pixel) >= clipCode) {
                    ++stats.rejectedOverExposed;
                    continue;
                }
                const unsigned char codes[3] = {pixel.r, pixel.g, pixel.b};
                for (std::size_t c = 0; c < 3; ++c) {
                    sum[c] += weightedRadiance[k][c][codes[c]];
                    weightSum[c] += weight[k][codes[c]];
                }
            }
            const Rgba8 shortest = rows[0][x];
            if (maxCode(shortest) >= clipCode) ++stats.overExposedInAll;
            const Rgba8 longest = rows[count - 1][x];
            const unsigned char shortCodes[3] = {shortest.r, shortest.g, shortest.b};
            const unsigned char longCodes[3] = {longest.r, longest.g, longest.b};
            glm::vec3 value;
            for (std::size_t c = 0; c < 3; ++c) {
                if (weightSum[c] > 0.0f) {
                    value[static_cast<glm::length_t>(c)] = sum[c] / weightSum[c];
                } else if (shortCodes[c] >= 128) {
                    value[static_cast<glm::length_t>(c)] = radiance[0][c][shortCodes[c]];
                } else {
                    value[static_cast<glm::length_t>(c)] = radiance[count - 1][c][longCodes[c]];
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
    if (Result<bool> valid = checkTimes(exposures.size(), seconds); !valid) return Error{valid.error()};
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
    for (glm::vec3& value : values) {
        value *= factor;
        // Only highlights (a lamp's few pixels) need the mapping.
        if (value.x > white || value.y > white || value.z > white) {
            value = {mapHighlight(value.x, scale), mapHighlight(value.y, scale), mapHighlight(value.z, scale)};
        }
    }
}

}  // namespace glint::camera
