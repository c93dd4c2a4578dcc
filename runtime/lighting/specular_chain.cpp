#include "lighting/specular_chain.h"

#include "lighting/equirect.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;
// The lobe is cut where the weight left outside the cone falls below this fraction of the total.
constexpr double kTruncatedWeightFraction = 1e-3;

// GGX (Trowbridge-Reitz) normal distribution, D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2).
double ggxDistribution(double cosHalfSquared, double alphaSquared) {
    const double denominator = cosHalfSquared * (alphaSquared - 1.0) + 1.0;
    return alphaSquared / (kPi * denominator * denominator);
}

// With n = v, h = normalize(n + l) bisects n and l, so (n.h)^2 = (1 + n.l) / 2 and the lobe weight
// D(h) max(n.l, 0) depends on n.l alone.
double lobeWeight(double cosAngle, double alphaSquared) {
    if (cosAngle <= 0.0) return 0.0;
    return ggxDistribution(0.5 * (1.0 + cosAngle), alphaSquared) * cosAngle;
}

// The angle between n and l inside which all but kTruncatedWeightFraction of the lobe weight lies:
// integral over theta of w(cos theta) sin theta, by the midpoint rule on a grid fine enough for alpha ~ 1e-3.
double lobeCutoffAngle(double alphaSquared) {
    constexpr int kSteps = 16384;
    const double step = 0.5 * kPi / kSteps;
    std::vector<double> cumulative(kSteps);
    double total = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        const double theta = (i + 0.5) * step;
        total += lobeWeight(std::cos(theta), alphaSquared) * std::sin(theta);
        cumulative[static_cast<std::size_t>(i)] = total;
    }
    const double kept = (1.0 - kTruncatedWeightFraction) * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), kept);
    return (static_cast<double>(it - cumulative.begin()) + 1.0) * step;
}

// One source row split into `phases` interleaved copies, each repeated three times around the row, so that
// column (phases * q + p) of any wrap is phase p at index q + width / phases (no modulo in the inner loop),
// and channel-separate so that the inner loop is a contiguous multiply-add the compiler vectorises.
struct PhasedRow {
    int phases = 1;
    int phaseLength = 0;  // width / phases
    std::vector<float> channels;  // [phase][channel][3 * phaseLength]

    const float* channel(int phase, int c) const {
        return channels.data() + (static_cast<std::ptrdiff_t>(phase) * 3 + c) * 3 * phaseLength;
    }
    void build(const glm::vec3* row, int width, int phaseCount) {
        phases = phaseCount;
        phaseLength = width / phaseCount;
        channels.resize(static_cast<std::size_t>(phases) * 3 * 3 * static_cast<std::size_t>(phaseLength));
        for (int p = 0; p < phases; ++p) {
            for (int c = 0; c < 3; ++c) {
                float* out = channels.data() + (static_cast<std::ptrdiff_t>(p) * 3 + c) * 3 * phaseLength;
                for (int repeat = 0; repeat < 3; ++repeat) {
                    for (int q = 0; q < phaseLength; ++q) out[repeat * phaseLength + q] = row[phases * q + p][c];
                }
            }
        }
    }
};

}  // namespace

// Sum over source texels l of L(l) w(n.l) dOmega / sum w(n.l) dOmega, restricted to the cap n.l > cos(cutoff).
// For an output row (theta_o) and a source row (theta_s), n.l = a cos(dphi) + b depends only on the longitude
// difference, and when the source is m times wider than the output the column offsets repeat for every output
// column: the weights of a row pair form one kernel over column offsets, and the pair's contribution is a
// circular 1D convolution. The cap bounds the rows to |theta_s - theta_o| <= cutoff and, per row pair, the
// offsets to cos(dphi) >= (cos(cutoff) - cos(theta_o) cos(theta_s)) / (sin(theta_o) sin(theta_s)).
void prefilterGgx(RadianceView source, float roughness, MutableRadianceView destination) {
    if (destination.empty()) return;
    const double alpha = static_cast<double>(roughness) * roughness;
    if (roughness <= 0.0f || source.empty()) {
        equirect::resample(source, destination);
        return;
    }
    // The kernel needs a whole number of source columns per output column.
    RadianceImage widened;
    if (source.width() % destination.width() != 0) {
        const int factor = std::max(1, (source.width() + destination.width() / 2) / destination.width());
        widened = RadianceImage(factor * destination.width(), source.height());
        equirect::resample(source, widened.view());
        source = widened.view();
    }
    const int sourceWidth = source.width();
    const int sourceHeight = source.height();
    const int outWidth = destination.width();
    const int outHeight = destination.height();
    const int phases = sourceWidth / outWidth;
    const double alphaSquared = alpha * alpha;
    const double columnAngle = 2.0 * kPi / sourceWidth;
    // Never narrower than a source texel, so that a near-mirror lobe still finds its neighbours.
    const double cutoff = std::max(lobeCutoffAngle(alphaSquared), 1.5 * kPi / sourceHeight);
    const double cosCutoff = std::cos(cutoff);

    std::vector<PhasedRow> rows(static_cast<std::size_t>(sourceHeight));
    for (int sy = 0; sy < sourceHeight; ++sy) rows[static_cast<std::size_t>(sy)].build(source.row(sy), sourceWidth, phases);

    // Output column c sits at source column c * phases + (phases - 1) / 2; source column c * phases + j is
    // at longitude offset dphi_j = columnAngle * ((phases - 1) / 2 - j).
    const double centreOffset = 0.5 * (phases - 1);
    std::vector<float> kernel;
    std::array<std::vector<float>, 3> sums;
    for (auto& channel : sums) channel.resize(static_cast<std::size_t>(outWidth));

    for (int oy = 0; oy < outHeight; ++oy) {
        const double thetaO = kPi * (oy + 0.5) / outHeight;
        const double sinThetaO = std::sin(thetaO);
        const double cosThetaO = std::cos(thetaO);
        for (auto& channel : sums) std::fill(channel.begin(), channel.end(), 0.0f);
        double weightSum = 0.0;

        const int firstRow = std::max(0, static_cast<int>(std::floor((thetaO - cutoff) / kPi * sourceHeight - 0.5)));
        const int lastRow = std::min(sourceHeight - 1, static_cast<int>(std::ceil((thetaO + cutoff) / kPi * sourceHeight - 0.5)));
        for (int sy = firstRow; sy <= lastRow; ++sy) {
            const double thetaS = kPi * (sy + 0.5) / sourceHeight;
            const double a = sinThetaO * std::sin(thetaS);
            const double b = cosThetaO * std::cos(thetaS);
            double maxOffsetAngle = kPi;  // the cap holds the whole row when it contains a pole
            if (a + b < cosCutoff) continue;  // even dphi = 0 is outside the cap
            if (b - a < cosCutoff) maxOffsetAngle = std::acos(std::clamp((cosCutoff - b) / a, -1.0, 1.0));
            const double maxOffsetColumns = maxOffsetAngle / columnAngle;
            int firstOffset = static_cast<int>(std::ceil(centreOffset - maxOffsetColumns));
            int lastOffset = static_cast<int>(std::floor(centreOffset + maxOffsetColumns));
            if (lastOffset - firstOffset + 1 > sourceWidth) {
                firstOffset = static_cast<int>(std::ceil(centreOffset - 0.5 * sourceWidth));
                lastOffset = firstOffset + sourceWidth - 1;
            }
            const double solidAngle = equirect::texelSolidAngle(sy, sourceWidth, sourceHeight);
            kernel.clear();
            for (int j = firstOffset; j <= lastOffset; ++j) {
                const double cosAngle = a * std::cos(columnAngle * (centreOffset - j)) + b;
                const double weight = lobeWeight(cosAngle, alphaSquared) * solidAngle;
                kernel.push_back(static_cast<float>(weight));
                weightSum += weight;
            }

            const PhasedRow& row = rows[static_cast<std::size_t>(sy)];
            for (int j = firstOffset; j <= lastOffset; ++j) {
                const float weight = kernel[static_cast<std::size_t>(j - firstOffset)];
                if (weight == 0.0f) continue;
                // Source column c * phases + j = phases * (c + shift) + phase, read from the middle repeat.
                const int phase = ((j % phases) + phases) % phases;
                const int shift = (j - phase) / phases + row.phaseLength;
                for (int c = 0; c < 3; ++c) {
                    const float* __restrict in = row.channel(phase, c) + shift;
                    float* __restrict out = sums[static_cast<std::size_t>(c)].data();
                    for (int x = 0; x < outWidth; ++x) out[x] += weight * in[x];
                }
            }
        }

        glm::vec3* destinationRow = destination.row(oy);
        const auto normalisation = static_cast<float>(weightSum > 0.0 ? 1.0 / weightSum : 0.0);
        for (int x = 0; x < outWidth; ++x) {
            destinationRow[x] = glm::vec3(sums[0][static_cast<std::size_t>(x)], sums[1][static_cast<std::size_t>(x)],
                                          sums[2][static_cast<std::size_t>(x)]) * normalisation;
        }
    }
}

std::vector<RadianceImage> buildSpecularChain(RadianceView mirror, int levels) {
    std::vector<RadianceImage> chain;
    levels = std::max(levels, 1);
    RadianceImage level0(mirror.width(), mirror.height());
    for (int y = 0; y < mirror.height(); ++y) std::copy_n(mirror.row(y), mirror.width(), &level0.at(0, y));
    chain.push_back(std::move(level0));

    // Each level is prefiltered from the mirror map downsampled to twice its own size, not from the previous
    // prefiltered level: a GGX lobe of one roughness convolved with another is not a GGX lobe.
    RadianceImage source = chain.front();
    for (int k = 1; k < levels; ++k) {
        const int width = std::max(1, mirror.width() >> k);
        const int height = std::max(1, mirror.height() >> k);
        if (k >= 2) {
            RadianceImage halved(std::max(1, mirror.width() >> (k - 1)), std::max(1, mirror.height() >> (k - 1)));
            equirect::resample(source.view(), halved.view());
            source = std::move(halved);
        }
        RadianceImage level(width, height);
        prefilterGgx(source.view(), static_cast<float>(k) / static_cast<float>(levels - 1), level.view());
        chain.push_back(std::move(level));
    }
    return chain;
}

}  // namespace glint
