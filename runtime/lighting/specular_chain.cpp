#include "lighting/specular_chain.h"

#include "lighting/equirect.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;
// The lobe is cut where the weight left outside the cone falls below this fraction of the total. At 1e-3 the
// studio probe kept 22% error at roughness 0.25 on its dark wall (the residual around its lamps is still 600
// times brighter than the wall); 1e-4 brings that to 3.6% for 15% more work (docs/lighting.md).
constexpr double kTruncatedWeightFraction = 1e-4;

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

struct LobeCutoff {
    double angle = 0.0;              // radians between n and l
    double truncatedFraction = 0.0;  // of the lobe weight outside the cone, below kTruncatedWeightFraction
};

// The smallest angle between n and l inside which all but kTruncatedWeightFraction of the lobe weight lies:
// integral over theta of w(cos theta) sin theta, by the midpoint rule on a grid fine enough for alpha ~ 1e-3.
LobeCutoff lobeCutoff(double alphaSquared) {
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
    if (it == cumulative.end() || !(total > 0.0)) return {0.5 * kPi, 0.0};
    return {(static_cast<double>(it - cumulative.begin()) + 1.0) * step, 1.0 - *it / total};
}

// One source row split into `phases` interleaved copies, each repeated three times around the row, so that
// column (phases * q + p) of any wrap is phase p at index q + width / phases (no modulo in the inner loop),
// and channel-separate so that the inner loop is a contiguous multiply-add the compiler vectorises.
struct PhasedRow {
    int phases = 1;
    int phaseLength = 0;  // width / phases
    std::vector<float> channels;  // [phase][channel][3 * phaseLength]

    // Channel c of source columns (x * phases + offset) for x = 0, 1, ...: contiguous in x.
    const float* column(int offset, int c) const {
        const int phase = ((offset % phases) + phases) % phases;
        const int shift = (offset - phase) / phases + phaseLength;  // into the middle repeat
        return channels.data() + (static_cast<std::ptrdiff_t>(phase) * 3 + c) * 3 * phaseLength + shift;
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

// The brightest texels of a map (lamps, the sun), kept apart from the rest so that they are summed exactly,
// at the mirror's resolution and with no cone: a light 1e5 times brighter than the room would otherwise turn
// the lobe weight outside the cone, or the shift of a light inside a coarse texel, into errors of tens of
// percent on the dark side of the room (84% at roughness 0.25 and 33% at roughness 1 on the studio probe).
struct BrightTexels {
    std::vector<float> cosTheta, sinTheta, cosPhi, sinPhi;
    std::vector<glm::vec3> radianceTimesSolidAngle;  // the part of the texel above the threshold, times dOmega
};

// Splits `map` into bright texels and the residual map, whose luminance is at most the threshold: the larger of
// kBrightOverMean times the mean luminance and the luminance of the (kMaxBrightTexels + 1)-th brightest texel.
constexpr double kBrightOverMean = 8.0;
constexpr std::size_t kMaxBrightTexels = 512;

float luminance(glm::vec3 rgb) { return 0.2126f * rgb.r + 0.7152f * rgb.g + 0.0722f * rgb.b; }

BrightTexels separateBrightTexels(RadianceView map, RadianceImage& residual) {
    residual = RadianceImage(map.width(), map.height());
    double meanLuminance = 0.0;
    std::vector<float> luminances;
    luminances.reserve(static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()));
    for (int y = 0; y < map.height(); ++y) {
        const double solidAngle = equirect::texelSolidAngle(y, map.width(), map.height());
        for (int x = 0; x < map.width(); ++x) {
            const float value = luminance(map.at(x, y));
            luminances.push_back(value);
            meanLuminance += value * solidAngle;
            residual.at(x, y) = map.at(x, y);
        }
    }
    meanLuminance /= 4.0 * kPi;
    float threshold = static_cast<float>(kBrightOverMean * meanLuminance);
    if (luminances.size() > kMaxBrightTexels) {
        std::vector<float> sorted = luminances;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(kMaxBrightTexels), sorted.end(), std::greater<>());
        threshold = std::max(threshold, sorted[kMaxBrightTexels]);
    }
    BrightTexels bright;
    if (!(threshold > 0.0f)) return bright;
    for (int y = 0; y < map.height(); ++y) {
        const double theta = kPi * (y + 0.5) / map.height();
        const double solidAngle = equirect::texelSolidAngle(y, map.width(), map.height());
        for (int x = 0; x < map.width(); ++x) {
            const float value = luminances[static_cast<std::size_t>(y) * map.width() + x];
            if (value <= threshold) continue;
            // Keep the hue: the residual is the texel scaled down to the threshold, the rest is bright.
            const glm::vec3 excess = map.at(x, y) * (1.0f - threshold / value);
            residual.at(x, y) = map.at(x, y) - excess;
            const double phi = 2.0 * kPi * ((x + 0.5) / map.width() - 0.5);
            bright.cosTheta.push_back(static_cast<float>(std::cos(theta)));
            bright.sinTheta.push_back(static_cast<float>(std::sin(theta)));
            bright.cosPhi.push_back(static_cast<float>(std::cos(phi)));
            bright.sinPhi.push_back(static_cast<float>(std::sin(phi)));
            bright.radianceTimesSolidAngle.push_back(excess * static_cast<float>(solidAngle));
        }
    }
    return bright;
}

// sum L w(n.l) dOmega / sum w(n.l) dOmega over the residual map inside the cap n.l > cos(cutoff), plus the
// bright texels with no cap.
//
// Residual: for an output row (theta_o) and a source row (theta_s), n.l = a cos(dphi) + b depends only on the
// longitude difference, and when the source is m times wider than the output the column offsets repeat for
// every output column: the weights of a row pair form one kernel over column offsets, and the pair's
// contribution is a circular 1D convolution. The cap bounds the rows to |theta_s - theta_o| <= cutoff and, per
// row pair, the offsets to cos(dphi) >= (cos(cutoff) - cos(theta_o) cos(theta_s)) / (sin(theta_o) sin(theta_s)).
//
// Normalisation: the cap's weight sum. The residual's truncated tail is thereby replaced by the residual's
// own weighted mean; the bright texels, summed with no cap, are scaled by (1 - truncated fraction) so that they
// share the full lobe's normalisation.
void prefilterSplit(RadianceView residual, const BrightTexels& bright, float roughness, MutableRadianceView destination) {
    // The kernel needs a whole number of source columns per output column.
    RadianceImage widened;
    if (residual.width() % destination.width() != 0) {
        const int factor = std::max(1, (residual.width() + destination.width() / 2) / destination.width());
        widened = RadianceImage(factor * destination.width(), residual.height());
        equirect::resample(residual, widened.view());
        residual = widened.view();
    }
    const int sourceWidth = residual.width();
    const int sourceHeight = residual.height();
    const int outWidth = destination.width();
    const int outHeight = destination.height();
    const int phases = sourceWidth / outWidth;
    const double alpha = static_cast<double>(roughness) * roughness;
    const double alphaSquared = alpha * alpha;
    const double columnAngle = 2.0 * kPi / sourceWidth;
    const LobeCutoff lobe = lobeCutoff(alphaSquared);
    // Never narrower than a source texel, so that a near-mirror lobe still finds its neighbours.
    const double cutoff = std::max(lobe.angle, 1.5 * kPi / sourceHeight);
    const double cosCutoff = std::cos(cutoff);
    const double brightScale = (1.0 - lobe.truncatedFraction) * alphaSquared / kPi;

    std::vector<PhasedRow> rows(static_cast<std::size_t>(sourceHeight));
    for (int sy = 0; sy < sourceHeight; ++sy) rows[static_cast<std::size_t>(sy)].build(residual.row(sy), sourceWidth, phases);

    std::vector<float> outCosPhi, outSinPhi;
    for (int x = 0; x < outWidth; ++x) {
        const double phi = 2.0 * kPi * ((x + 0.5) / outWidth - 0.5);
        outCosPhi.push_back(static_cast<float>(std::cos(phi)));
        outSinPhi.push_back(static_cast<float>(std::sin(phi)));
    }

    // Output column c sits at source column c * phases + (phases - 1) / 2; source column c * phases + j is
    // at longitude offset dphi_j = columnAngle * ((phases - 1) / 2 - j).
    const double centreOffset = 0.5 * (phases - 1);
    // cos(dphi_j) for every offset a row pair can reach, |dphi| <= pi.
    const int lowestOffset = static_cast<int>(std::floor(centreOffset - 0.5 * sourceWidth)) - 1;
    std::vector<double> cosOffsets;
    for (int j = lowestOffset; j <= lowestOffset + sourceWidth + 2; ++j) cosOffsets.push_back(std::cos(columnAngle * (centreOffset - j)));
    const auto cosOffset = [&](int j) { return cosOffsets[static_cast<std::size_t>(j - lowestOffset)]; };
    std::vector<float> kernel;
    std::array<std::vector<float>, 3> rowPairSums;
    std::array<std::vector<double>, 3> sums;
    for (auto& channel : rowPairSums) channel.resize(static_cast<std::size_t>(outWidth));
    for (auto& channel : sums) channel.resize(static_cast<std::size_t>(outWidth));

    for (int oy = 0; oy < outHeight; ++oy) {
        const double thetaO = kPi * (oy + 0.5) / outHeight;
        const double sinThetaO = std::sin(thetaO);
        const double cosThetaO = std::cos(thetaO);
        for (auto& channel : sums) std::fill(channel.begin(), channel.end(), 0.0);
        double weightSum = 0.0;

        const int firstRow = std::max(0, static_cast<int>(std::floor((thetaO - cutoff) / kPi * sourceHeight - 0.5)));
        const int lastRow = std::min(sourceHeight - 1, static_cast<int>(std::ceil((thetaO + cutoff) / kPi * sourceHeight - 0.5)));
        for (int sy = firstRow; sy <= lastRow; ++sy) {
            const double thetaS = kPi * (sy + 0.5) / sourceHeight;
            const double a = sinThetaO * std::sin(thetaS);
            const double b = cosThetaO * std::cos(thetaS);
            if (a + b < cosCutoff) continue;  // even dphi = 0 is outside the cap
            double maxOffsetAngle = kPi;      // the cap holds the whole row when it contains a pole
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
                const double cosAngle = a * cosOffset(j) + b;
                const auto weight = static_cast<float>(lobeWeight(cosAngle, alphaSquared) * solidAngle);
                kernel.push_back(weight);
                weightSum += weight;
            }

            const PhasedRow& row = rows[static_cast<std::size_t>(sy)];
            for (auto& channel : rowPairSums) std::fill(channel.begin(), channel.end(), 0.0f);
            for (int j = firstOffset; j <= lastOffset; ++j) {
                // Offsets j and (phases - 1 - j) lie at the same |dphi|: one multiply serves both.
                const int mirrored = phases - 1 - j;
                if (mirrored < j && mirrored >= firstOffset) continue;  // done with its partner
                const float weight = kernel[static_cast<std::size_t>(j - firstOffset)];
                if (weight == 0.0f) continue;
                const bool paired = mirrored > j && mirrored <= lastOffset;
                for (int c = 0; c < 3; ++c) {
                    const float* __restrict in = row.column(j, c);
                    float* __restrict out = rowPairSums[static_cast<std::size_t>(c)].data();
                    if (paired) {
                        const float* __restrict partner = row.column(mirrored, c);
                        for (int x = 0; x < outWidth; ++x) out[x] += weight * (in[x] + partner[x]);
                    } else {
                        for (int x = 0; x < outWidth; ++x) out[x] += weight * in[x];
                    }
                }
            }
            // Float within a row pair (a few hundred terms), double across row pairs.
            for (std::size_t c = 0; c < 3; ++c) {
                for (std::size_t x = 0; x < static_cast<std::size_t>(outWidth); ++x) sums[c][x] += rowPairSums[c][x];
            }
        }

        // Bright texels: every one, with the exact lobe weight D(h) max(n.l, 0) (alpha^2 / pi folded into the scale).
        for (auto& channel : rowPairSums) std::fill(channel.begin(), channel.end(), 0.0f);
        const auto alphaSquaredMinusOne = static_cast<float>(alphaSquared - 1.0);
        for (std::size_t i = 0; i < bright.radianceTimesSolidAngle.size(); ++i) {
            const auto a = static_cast<float>(sinThetaO) * bright.sinTheta[i];
            const auto b = static_cast<float>(cosThetaO) * bright.cosTheta[i];
            const float cosPhiB = bright.cosPhi[i];
            const float sinPhiB = bright.sinPhi[i];
            const glm::vec3 energy = bright.radianceTimesSolidAngle[i];
            float* __restrict red = rowPairSums[0].data();
            float* __restrict green = rowPairSums[1].data();
            float* __restrict blue = rowPairSums[2].data();
            for (int x = 0; x < outWidth; ++x) {
                const float cosAngle = a * (outCosPhi[static_cast<std::size_t>(x)] * cosPhiB + outSinPhi[static_cast<std::size_t>(x)] * sinPhiB) + b;
                const float denominator = 0.5f * (1.0f + cosAngle) * alphaSquaredMinusOne + 1.0f;
                const float weight = std::max(cosAngle, 0.0f) / (denominator * denominator);
                red[x] += weight * energy.r;
                green[x] += weight * energy.g;
                blue[x] += weight * energy.b;
            }
        }

        glm::vec3* destinationRow = destination.row(oy);
        const double normalisation = weightSum > 0.0 ? 1.0 / weightSum : 0.0;
        for (std::size_t x = 0; x < static_cast<std::size_t>(outWidth); ++x) {
            const glm::dvec3 residualSum(sums[0][x], sums[1][x], sums[2][x]);
            const glm::dvec3 brightSum(rowPairSums[0][x], rowPairSums[1][x], rowPairSums[2][x]);
            destinationRow[x] = glm::vec3((residualSum + brightSum * brightScale) * normalisation);
        }
    }
}

}  // namespace

void prefilterGgx(RadianceView source, float roughness, MutableRadianceView destination) {
    if (destination.empty()) return;
    if (roughness <= 0.0f || source.empty()) {
        equirect::resample(source, destination);
        return;
    }
    RadianceImage residual;
    const BrightTexels bright = separateBrightTexels(source, residual);
    prefilterSplit(residual.view(), bright, roughness, destination);
}

std::vector<RadianceImage> buildSpecularChain(RadianceView mirror, int levels) {
    std::vector<RadianceImage> chain;
    levels = std::max(levels, 1);
    RadianceImage level0(mirror.width(), mirror.height());
    for (int y = 0; y < mirror.height(); ++y) std::copy_n(mirror.row(y), mirror.width(), &level0.at(0, y));
    chain.push_back(std::move(level0));
    if (levels == 1 || mirror.empty()) return chain;

    // Each level is prefiltered from the mirror map downsampled to twice its own size, not from the previous
    // prefiltered level: a GGX lobe of one roughness convolved with another is not a GGX lobe. The bright
    // texels stay at the mirror's resolution for every level; only the residual is downsampled.
    RadianceImage source;
    const BrightTexels bright = separateBrightTexels(mirror, source);
    for (int k = 1; k < levels; ++k) {
        const int width = std::max(1, mirror.width() >> k);
        const int height = std::max(1, mirror.height() >> k);
        if (k >= 2) {
            RadianceImage halved(std::max(1, mirror.width() >> (k - 1)), std::max(1, mirror.height() >> (k - 1)));
            equirect::resample(source.view(), halved.view());
            source = std::move(halved);
        }
        RadianceImage level(width, height);
        prefilterSplit(source.view(), bright, static_cast<float>(k) / static_cast<float>(levels - 1), level.view());
        chain.push_back(std::move(level));
    }
    return chain;
}

}  // namespace glint
