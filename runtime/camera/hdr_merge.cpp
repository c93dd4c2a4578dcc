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

}  // namespace

Result<MergeStats> mergeExposures(std::span<const Exposure> exposures, const InverseResponse& response,
                                  const MergeSettings& settings, MutableRadianceView out) {
    const std::size_t count = exposures.size();
    if (count == 0) return Error{"HDR merge needs at least one exposure"};
    if (count > kMaxExposures) {
        return Error{"HDR merge takes at most " + std::to_string(kMaxExposures) + " exposures, got " + std::to_string(count)};
    }
    for (std::size_t i = 0; i < count; ++i) {
        const Exposure& exposure = exposures[i];
        if (!std::isfinite(exposure.exposureSeconds) || exposure.exposureSeconds <= 0.0) {
            return Error{"exposure " + std::to_string(i) + " has exposure time " +
                         std::to_string(exposure.exposureSeconds) + " s"};
        }
        if (exposure.frame.width() != out.width() || exposure.frame.height() != out.height()) {
            return Error{"exposure " + std::to_string(i) + " is " + std::to_string(exposure.frame.width()) + "x" +
                         std::to_string(exposure.frame.height()) + ", the merge output is " +
                         std::to_string(out.width()) + "x" + std::to_string(out.height())};
        }
    }

    // Per-call tables on the stack: f^-1(Z) / t per exposure and channel, and the hat weight per code.
    std::array<std::size_t, kMaxExposures> order{};
    std::iota(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), std::size_t{0});
    std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count),
              [&](std::size_t a, std::size_t b) { return exposures[a].exposureSeconds < exposures[b].exposureSeconds; });
    std::array<std::array<std::array<float, kCodes>, 3>, kMaxExposures> radiance{};
    for (std::size_t k = 0; k < count; ++k) {
        const float inverseTime = static_cast<float>(1.0 / exposures[order[k]].exposureSeconds);
        for (int channel = 0; channel < 3; ++channel) {
            for (int code = 0; code < kCodes; ++code) {
                radiance[k][static_cast<std::size_t>(channel)][static_cast<std::size_t>(code)] =
                    response.linear(channel, code) * inverseTime;
            }
        }
    }
    // Hat weight times exposure time: the hat says how well exposed a code is; the time says how much the
    // exposure's noise is amplified when divided back out (a short exposure's dark codes are 1/t noisier).
    std::array<std::array<float, kCodes>, kMaxExposures> weight{};
    for (std::size_t k = 0; k < count; ++k) {
        const float time = static_cast<float>(exposures[order[k]].exposureSeconds / exposures[order[count - 1]].exposureSeconds);
        for (int code = 0; code < kCodes; ++code) weight[k][static_cast<std::size_t>(code)] = hatWeight(code) * time;
    }

    MergeStats stats;
    stats.pixels = static_cast<std::size_t>(out.width()) * static_cast<std::size_t>(out.height());
    std::array<const Rgba8*, kMaxExposures> rows{};
    for (int y = 0; y < out.height(); ++y) {
        for (std::size_t k = 0; k < count; ++k) rows[k] = exposures[order[k]].frame.row(y);
        glm::vec3* outRow = out.row(y);
        for (int x = 0; x < out.width(); ++x) {
            float sum[3] = {0.0f, 0.0f, 0.0f};
            float weightSum[3] = {0.0f, 0.0f, 0.0f};
            for (std::size_t k = 0; k < count; ++k) {
                const Rgba8 pixel = rows[k][x];
                // Rejection (seed 4.4): a longer exposure that reaches the clip code anywhere is not credible.
                if (k > 0 && maxCode(pixel) >= settings.clipCode) {
                    ++stats.rejectedOverExposed;
                    continue;
                }
                const unsigned char codes[3] = {pixel.r, pixel.g, pixel.b};
                for (std::size_t c = 0; c < 3; ++c) {
                    const float w = weight[k][codes[c]];
                    sum[c] += w * radiance[k][c][codes[c]];
                    weightSum[c] += w;
                }
            }
            const Rgba8 shortest = rows[0][x];
            if (maxCode(shortest) >= settings.clipCode) ++stats.overExposedInAll;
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
            outRow[x] = value;
        }
    }
    return stats;
}

float brightestWellExposed(double longestExposureSeconds, const InverseResponse& response, const MergeSettings& settings) {
    const int code = std::clamp(settings.clipCode - 1, 1, kCodes - 1);
    float brightest = 0.0f;
    for (int channel = 0; channel < 3; ++channel) brightest = std::max(brightest, response.linear(channel, code));
    return static_cast<float>(brightest / longestExposureSeconds);
}

float scaleValue(float radiance, float brightest, const RadianceScale& scale) {
    const float scaled = radiance * (scale.wellExposedWhite / brightest);
    const float white = scale.wellExposedWhite;
    if (scaled <= white || scale.highlights == RadianceScale::Highlights::Keep) return scaled;
    if (scale.highlights == RadianceScale::Highlights::Clip) return std::min(scaled, scale.ceiling);
    const float headroom = scale.ceiling - white;
    if (headroom <= 0.0f) return white;
    return white + headroom * (1.0f - std::exp(-(scaled - white) / headroom));
}

void scaleRadiance(RadianceView in, float brightest, const RadianceScale& scale, MutableRadianceView out) {
    for (int y = 0; y < in.height(); ++y) {
        const glm::vec3* inRow = in.row(y);
        glm::vec3* outRow = out.row(y);
        for (int x = 0; x < in.width(); ++x) {
            const glm::vec3 value = inRow[x];
            outRow[x] = {scaleValue(value.x, brightest, scale), scaleValue(value.y, brightest, scale),
                         scaleValue(value.z, brightest, scale)};
        }
    }
}

}  // namespace glint::camera
