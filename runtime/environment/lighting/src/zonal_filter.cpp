#include "zonal_filter.h"

#include "lighting/equirect.h"
#include "lane_fft.h"
#include "lighting/simd.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

// A harmonic of one row pair's kernel is dropped when it is below this fraction of the output row's total weight
// (the sum of every pair's zeroth harmonic). Far row pairs see a smooth, small lobe and keep few harmonics; near
// pairs of a narrow lobe keep them all. 1e-7 cuts the work of the chain by 40% against 1e-5 relative to each pair's
// own weight; the largest cost is 1.7% at one texel of level 1 on the studio probe, whose lamps are 1e4 times its
// walls (docs/lighting.md); 1e-6 reached 7% there.
constexpr double kDroppedHarmonic = 1e-7;

double kernelWeight(const ZonalKernel& kernel, double cosAngle) {
    if (cosAngle <= 0.0) return 0.0;
    if (kernel.shape == ZonalKernel::Shape::ClampedCosine) return cosAngle / kPi;
    // GGX with n = v: h bisects n and l, (n.h)^2 = (1 + n.l) / 2.
    const double denominator = 0.5 * (1.0 + cosAngle) * (kernel.alphaSquared - 1.0) + 1.0;
    return kernel.alphaSquared / (kPi * denominator * denominator) * cosAngle;
}

// For output row o and source row s the weights of a source column depend only on the longitude offset, and
// with the source F times as wide as the output (F whole) every output column sees the same offsets
// 2 pi (n + e) / Ws, e = 0 (F odd) or 1/2 (F even). The pair contributes the circular convolution of the row
// with that kernel: per frequency m the product kappa_os(m) Lhat_s(m), kappa real because the kernel is even.
// Output row o's spectrum is the sum over s, shifted by the output columns' phase (F - 1) / 2 source columns
// and folded onto the output's Wo frequencies (sampling every F-th column of the convolution).
//
// Mirroring both rows about the equator leaves kappa unchanged: kappa_o's = kappa_os' (o' = Ho - 1 - o,
// s' = Hs - 1 - s). So with P_o = sum_s (kappa_os + kappa_os') / 2 (L_s + L_s') and
// Q_o = sum_s (kappa_os - kappa_os') / 2 (L_s - L_s') over the upper half of the source rows, row o's spectrum
// is P_o + Q_o and row o''s is P_o - Q_o: half the products of the full sum over every (o, s).
//
// The spectrum holds blocks of as many frequencies as the filter's vectors have lanes (4, or 8 with AVX2:
// EquirectSpectrum::lanes), and the tables are built for that width. Per block, output row and parity, each
// group of kGroupLanes frequencies has a run of source rows where one of its lanes is kept; a block walks the
// union of its groups' runs, with the coefficients zero in a group outside its own run. The zeros add exactly
// nothing (s + 0 * x = s for finite x), so every width gives the sums of 4-lane blocks, whose runs are the
// tightest.
constexpr int kGroupLanes = 4;
constexpr int kMaxGroups = kFloatLanes / kGroupLanes;

struct Run {
    int firstSourceRow = 0;
    int count = 0;
    std::size_t offset = 0;  // into coefficients, in floats: `lanes` per source row
};

struct FilterTables {
    ZonalKernel kernel;
    int sourceWidth = 0, sourceHeight = 0, outWidth = 0, outHeight = 0;
    int lanes = kGroupLanes;                 // frequencies per block
    int blocks = 0;
    std::vector<Run> runs;                   // [block][output row < (Ho + 1) / 2][parity]
    std::vector<FloatLanes> coefficients;    // kappa, `lanes` floats per run and source row
    std::vector<float> phaseRe, phaseIm;     // per frequency (blocks * lanes)
    std::vector<float> rowScale;             // per output row: 1 / (Ws * weight sum) or 1 / Ws
    std::vector<double> lightScale;          // per output row: 1 / weight sum or 1, for the point lights
    std::vector<glm::vec3> outDirections;    // the output texels' directions, for the point lights
    LaneFft inverse{1};

    const Run& run(int block, int row, int parity) const {
        return runs[(static_cast<std::size_t>(block) * ((outHeight + 1) / 2) + static_cast<std::size_t>(row)) * 2 +
                    static_cast<std::size_t>(parity)];
    }
    const float* coefficientFloats() const { return coefficients.front().lane; }
};

std::unique_ptr<FilterTables> buildTables(const ZonalKernel& kernel, int sourceWidth, int sourceHeight, int outWidth, int outHeight,
                                          int lanes) {
    auto tables = std::make_unique<FilterTables>();
    tables->kernel = kernel;
    tables->sourceWidth = sourceWidth;
    tables->sourceHeight = sourceHeight;
    tables->outWidth = outWidth;
    tables->outHeight = outHeight;
    tables->lanes = lanes;
    tables->inverse = LaneFft(outWidth);
    tables->outDirections = equirect::Tables::build(outWidth, outHeight).texelDirections;
    const int factor = sourceWidth / outWidth;
    const double shift = factor % 2 == 0 ? 0.5 : 0.0;
    const int harmonics = sourceWidth / 2 + 1;
    const int halfOut = (outHeight + 1) / 2, halfSource = (sourceHeight + 1) / 2;
    tables->blocks = (harmonics + lanes - 1) / lanes;

    // kappa[(o * harmonics + m) * Hs + s] for the upper half of the output rows; the zeroth harmonic summed in
    // double, it sets the normalisation.
    std::vector<float> kappa(static_cast<std::size_t>(halfOut) * harmonics * sourceHeight);
    std::vector<double> rowWeights;
    std::vector<double> solidAngles, sinSource, cosSource, cosOffsets;
    for (int s = 0; s < sourceHeight; ++s) {
        const double theta = kPi * (s + 0.5) / sourceHeight;
        solidAngles.push_back(equirect::texelSolidAngle(s, sourceWidth, sourceHeight));
        sinSource.push_back(std::sin(theta));
        cosSource.push_back(std::cos(theta));
    }
    for (int n = 0; n < sourceWidth; ++n) cosOffsets.push_back(std::cos(2.0 * kPi * (n + shift) / sourceWidth));
    const LaneFft forward(sourceWidth);
    std::vector<float> re(static_cast<std::size_t>(sourceWidth) * sourceHeight), im(re.size());
    std::vector<double> mean(static_cast<std::size_t>(sourceHeight));
    for (int o = 0; o < outHeight; ++o) {
        const double theta = kPi * (o + 0.5) / outHeight;
        double weightSum = 0.0;
        for (int s = 0; s < sourceHeight; ++s) {
            const double a = std::sin(theta) * sinSource[static_cast<std::size_t>(s)];
            const double b = std::cos(theta) * cosSource[static_cast<std::size_t>(s)];
            double sum = 0.0;
            for (int n = 0; n < sourceWidth; ++n) {
                const double weight = kernelWeight(kernel, a * cosOffsets[static_cast<std::size_t>(n)] + b) *
                                      solidAngles[static_cast<std::size_t>(s)];
                re[static_cast<std::size_t>(n) * sourceHeight + s] = static_cast<float>(weight);
                im[static_cast<std::size_t>(n) * sourceHeight + s] = 0.0f;
                sum += weight;
            }
            mean[static_cast<std::size_t>(s)] = sum;
            weightSum += sum;
        }
        rowWeights.push_back(weightSum);
        const bool normalise = kernel.shape == ZonalKernel::Shape::Ggx;
        tables->rowScale.push_back(static_cast<float>(1.0 / (sourceWidth * (normalise ? std::max(weightSum, 1e-300) : 1.0))));
        tables->lightScale.push_back(normalise ? 1.0 / std::max(weightSum, 1e-300) : 1.0);
        if (o >= halfOut) continue;  // the lower half's kappa is the upper half's, mirrored
        forward.forward(re.data(), im.data(), sourceHeight);
        for (int m = 0; m < harmonics; ++m) {
            // kappa_m = Ghat_m exp(-2 pi i m e / Ws), real.
            const double angle = 2.0 * kPi * m * shift / sourceWidth;
            const float c = static_cast<float>(std::cos(angle)), sn = static_cast<float>(std::sin(angle));
            for (int s = 0; s < sourceHeight; ++s) {
                const std::size_t from = static_cast<std::size_t>(m) * sourceHeight + s;
                kappa[(static_cast<std::size_t>(o) * harmonics + m) * sourceHeight + s] =
                    m == 0 ? static_cast<float>(mean[static_cast<std::size_t>(s)]) : re[from] * c + im[from] * sn;
            }
        }
    }

    // The coefficient of a mirrored row pair's sum (parity 0) or difference (parity 1); an odd height's middle
    // row enters the sum alone.
    const auto coefficient = [&](int o, int m, int s, int parity) -> float {
        if (m >= harmonics) return 0.0f;
        const float* row = kappa.data() + (static_cast<std::size_t>(o) * harmonics + m) * sourceHeight;
        const int partner = sourceHeight - 1 - s;
        if (partner == s) return parity == 0 ? row[s] : 0.0f;
        return 0.5f * (parity == 0 ? row[s] + row[partner] : row[s] - row[partner]);
    };
    // A pair's sum and difference are kept where either row's kappa is, so that every product the full sum would
    // keep is kept.
    const auto kept = [&](int o, int m, int s, double dropped) {
        if (m >= harmonics) return false;
        const float* row = kappa.data() + (static_cast<std::size_t>(o) * harmonics + m) * sourceHeight;
        return std::max(std::abs(row[s]), std::abs(row[sourceHeight - 1 - s])) >= dropped;
    };
    // Per block, output row and parity, each group's run of source rows where one of its lanes is kept, and the
    // union of the groups' runs.
    const int groups = lanes / kGroupLanes;
    std::vector<float> coefficients;
    for (int block = 0; block < tables->blocks; ++block) {
        for (int o = 0; o < halfOut; ++o) {
            const double dropped = kDroppedHarmonic * rowWeights[static_cast<std::size_t>(o)];
            for (int parity = 0; parity < 2; ++parity) {
                int groupFirst[kMaxGroups], groupEnd[kMaxGroups];
                int first = -1, end = -1;
                for (int group = 0; group < groups; ++group) {
                    groupFirst[group] = -1, groupEnd[group] = -1;
                    for (int s = 0; s < halfSource; ++s) {
                        if (parity == 1 && 2 * s + 1 == sourceHeight) continue;  // the middle row has no difference
                        for (int lane = group * kGroupLanes; lane < (group + 1) * kGroupLanes; ++lane) {
                            if (!kept(o, block * lanes + lane, s, dropped)) continue;
                            if (groupFirst[group] < 0) groupFirst[group] = s;
                            groupEnd[group] = s + 1;
                        }
                    }
                    if (groupFirst[group] < 0) continue;
                    first = first < 0 ? groupFirst[group] : std::min(first, groupFirst[group]);
                    end = std::max(end, groupEnd[group]);
                }
                Run run{std::max(first, 0), first < 0 ? 0 : end - first, coefficients.size()};
                for (int s = run.firstSourceRow; s < run.firstSourceRow + run.count; ++s) {
                    for (int lane = 0; lane < lanes; ++lane) {
                        const int group = lane / kGroupLanes;
                        const bool inside = groupFirst[group] >= 0 && s >= groupFirst[group] && s < groupEnd[group];
                        coefficients.push_back(inside ? coefficient(o, block * lanes + lane, s, parity) : 0.0f);
                    }
                }
                tables->runs.push_back(run);
            }
        }
    }
    tables->coefficients.assign(coefficients.size() / kFloatLanes + 1, FloatLanes{});
    std::copy(coefficients.begin(), coefficients.end(), tables->coefficients.front().lane);
    tables->phaseRe.assign(static_cast<std::size_t>(tables->blocks) * lanes, 0.0f);
    tables->phaseIm.assign(tables->phaseRe.size(), 0.0f);
    for (int m = 0; m < harmonics; ++m) {
        const double angle = 2.0 * kPi * m * 0.5 * (factor - 1) / sourceWidth;
        tables->phaseRe[static_cast<std::size_t>(m)] = static_cast<float>(std::cos(angle));
        tables->phaseIm[static_cast<std::size_t>(m)] = static_cast<float>(std::sin(angle));
    }
    return tables;
}

const FilterTables& cachedTables(const ZonalKernel& kernel, int sourceWidth, int sourceHeight, int outWidth, int outHeight,
                                 int lanes) {
    static std::mutex mutex;
    static std::vector<std::unique_ptr<FilterTables>> cache;
    std::lock_guard lock(mutex);
    for (const auto& tables : cache) {
        if (tables->kernel == kernel && tables->sourceWidth == sourceWidth && tables->sourceHeight == sourceHeight &&
            tables->outWidth == outWidth && tables->outHeight == outHeight && tables->lanes == lanes) {
            return *tables;
        }
    }
    cache.push_back(buildTables(kernel, sourceWidth, sourceHeight, outWidth, outHeight, lanes));
    return *cache.back();
}

// Per-thread buffers, so that a bake allocates nothing once warm.
struct Workspace {
    std::vector<float> re, im;                // output spectra, [frequency][lane]
    std::vector<float> harmonicRe, harmonicIm; // one block's spectra, [lane][signal]
};

// sums[k] = sum over the run's source rows of kappa * rows[k], k = channel re, channel im: the inner loop of every
// zonal filter. The six sums stay in registers, one lane per frequency, so each source row costs seven loads and
// six multiply-adds and nothing is stored until the run ends. V has the block's lanes.
template <class V>
GLINT_ALWAYS_INLINE void accumulateRun(const Run& run, const float* __restrict coefficients, const float* __restrict rows,
                                       V* __restrict sums) {
    constexpr int lanes = kLaneWidth<V>;
    const float* kappa = coefficients + run.offset;
    const float* row = rows + static_cast<std::ptrdiff_t>(run.firstSourceRow) * 6 * lanes;
    V s0{}, s1{}, s2{}, s3{}, s4{}, s5{};
    for (int i = 0; i < run.count; ++i, row += 6 * lanes, kappa += lanes) {
        const V k = loadFloats<V>(kappa);
        s0 += k * loadFloats<V>(row);
        s1 += k * loadFloats<V>(row + lanes);
        s2 += k * loadFloats<V>(row + 2 * lanes);
        s3 += k * loadFloats<V>(row + 3 * lanes);
        s4 += k * loadFloats<V>(row + 4 * lanes);
        s5 += k * loadFloats<V>(row + 5 * lanes);
    }
    sums[0] = s0, sums[1] = s1, sums[2] = s2, sums[3] = s3, sums[4] = s4, sums[5] = s5;
}

// Adds harmonic m of every output signal (re[signal], im[signal], already shifted to the output columns) to the
// inverse transform's input: it lands on m mod Wo, its conjugate (-m) on -m mod Wo. Signal l < pairs is the real
// part of lane l, signal l >= pairs the imaginary part of lane l - pairs, entering as i times its value.
GLINT_ALWAYS_INLINE void fold(int m, int sourceWidth, int outWidth, int signals, const float* __restrict re,
                              const float* __restrict im, float* __restrict zRe, float* __restrict zIm) {
    const int pairs = (signals + 1) / 2;
    const int q = m % outWidth;
    float* toRe = zRe + static_cast<std::ptrdiff_t>(q) * pairs;
    float* toIm = zIm + static_cast<std::ptrdiff_t>(q) * pairs;
    for (int l = 0; l < pairs; ++l) toRe[l] += re[l], toIm[l] += im[l];
    for (int l = 0; l < signals - pairs; ++l) toRe[l] -= im[pairs + l], toIm[l] += re[pairs + l];
    if (m == 0 || 2 * m >= sourceWidth) return;  // no distinct conjugate
    const int mirrored = (outWidth - q) % outWidth;
    toRe = zRe + static_cast<std::ptrdiff_t>(mirrored) * pairs;
    toIm = zIm + static_cast<std::ptrdiff_t>(mirrored) * pairs;
    for (int l = 0; l < pairs; ++l) toRe[l] += re[l], toIm[l] -= im[l];
    for (int l = 0; l < signals - pairs; ++l) toRe[l] += im[pairs + l], toIm[l] += re[pairs + l];
}

// Row o's harmonics of channel c, shifted to the output columns and scaled by the row's normalisation (the
// inverse transform is linear), into the block's [lane][signal] buffers.
template <class V>
GLINT_ALWAYS_INLINE void keep(int o, int outHeight, int signals, float scale, const V* spectrum, V phaseRe, V phaseIm,
                              float* __restrict harmonicRe, float* __restrict harmonicIm) {
    phaseRe *= scale;
    phaseIm *= scale;
    for (int c = 0; c < 3; ++c) {
        const V re = spectrum[2 * c] * phaseRe - spectrum[2 * c + 1] * phaseIm;
        const V im = spectrum[2 * c] * phaseIm + spectrum[2 * c + 1] * phaseRe;
        for (int lane = 0; lane < kLaneWidth<V>; ++lane) {
            const std::size_t at = static_cast<std::size_t>(lane) * signals + static_cast<std::size_t>(c * outHeight + o);
            harmonicRe[at] = re[lane];
            harmonicIm[at] = im[lane];
        }
    }
}

// The per-block work of filterAligned: the accumulation over source rows, the split into mirrored rows and the
// scatter of the harmonics into the inverse transform's input.
template <class V>
GLINT_ALWAYS_INLINE void filterBlocks(const EquirectSpectrum& source, const FilterTables& tables, Workspace& workspace) {
    constexpr int lanes = kLaneWidth<V>;
    const int outWidth = tables.outWidth, outHeight = tables.outHeight, halfOut = (outHeight + 1) / 2;
    const int signals = 3 * outHeight;
    float* zRe = workspace.re.data();
    float* zIm = workspace.im.data();
    const int frequencies = source.frequencies();
    for (int block = 0; block < tables.blocks; ++block) {
        const float* sums = source.mirrored(block, 0);
        const float* differences = source.mirrored(block, 1);
        const V pr = loadFloats<V>(tables.phaseRe.data() + static_cast<std::ptrdiff_t>(block) * lanes);
        const V pi = loadFloats<V>(tables.phaseIm.data() + static_cast<std::ptrdiff_t>(block) * lanes);
        for (int o = 0; o < halfOut; ++o) {
            V p[6], q[6];
            accumulateRun<V>(tables.run(block, o, 0), tables.coefficientFloats(), sums, p);
            accumulateRun<V>(tables.run(block, o, 1), tables.coefficientFloats(), differences, q);
            V upper[6], lower[6];
            for (int k = 0; k < 6; ++k) upper[k] = p[k] + q[k], lower[k] = p[k] - q[k];
            keep<V>(o, outHeight, signals, tables.rowScale[static_cast<std::size_t>(o)], upper, pr, pi,
                    workspace.harmonicRe.data(), workspace.harmonicIm.data());
            if (outHeight - 1 - o != o) {
                keep<V>(outHeight - 1 - o, outHeight, signals, tables.rowScale[static_cast<std::size_t>(outHeight - 1 - o)],
                        lower, pr, pi, workspace.harmonicRe.data(), workspace.harmonicIm.data());
            }
        }
        for (int lane = 0; lane < lanes && block * lanes + lane < frequencies; ++lane) {
            const std::size_t at = static_cast<std::size_t>(lane) * signals;
            fold(block * lanes + lane, source.width, outWidth, signals, workspace.harmonicRe.data() + at,
                 workspace.harmonicIm.data() + at, zRe, zIm);
        }
    }
}

void filterBlocksBaseline(const EquirectSpectrum& source, const FilterTables& tables, Workspace& workspace) {
    filterBlocks<Lanes4>(source, tables, workspace);
}

#if GLINT_HAVE_AVX2_PATH
GLINT_TARGET_AVX2 void filterBlocksAvx2(const EquirectSpectrum& source, const FilterTables& tables, Workspace& workspace) {
    filterBlocks<Lanes8>(source, tables, workspace);
}
#endif

void filterAligned(const EquirectSpectrum& source, const FilterTables& tables, MutableRadianceView destination) {
    thread_local Workspace workspace;
    const int outWidth = tables.outWidth, outHeight = tables.outHeight;
    const int signals = 3 * outHeight;  // c * Ho + o
    const int pairs = (signals + 1) / 2;  // two real output rows per complex inverse transform
    workspace.re.assign(static_cast<std::size_t>(outWidth) * pairs, 0.0f);
    workspace.im.assign(workspace.re.size(), 0.0f);
    workspace.harmonicRe.resize(static_cast<std::size_t>(kFloatLanes) * signals);
    workspace.harmonicIm.resize(workspace.harmonicRe.size());
    // The tables were built for the spectrum's width (applyZonalFilter), which names the copy that walks them.
#if GLINT_HAVE_AVX2_PATH
    if (tables.lanes == kLaneWidth<Lanes8>) {
        filterBlocksAvx2(source, tables, workspace);
    } else {
        filterBlocksBaseline(source, tables, workspace);
    }
#else
    filterBlocksBaseline(source, tables, workspace);
#endif
    float* zRe = workspace.re.data();
    float* zIm = workspace.im.data();
    tables.inverse.inverse(zRe, zIm, pairs);
    // Rounding leaves tiny negatives where every weight is zero; radiance is never negative.
    for (std::size_t i = 0; i < workspace.re.size(); ++i) zRe[i] = std::max(zRe[i], 0.0f), zIm[i] = std::max(zIm[i], 0.0f);
    for (int o = 0; o < outHeight; ++o) {
        glm::vec3* row = destination.row(o);
        for (int c = 0; c < 3; ++c) {
            const int signal = c * outHeight + o;
            const bool real = signal < pairs;
            const float* values = (real ? zRe : zIm) + (real ? signal : signal - pairs);
            for (int x = 0; x < outWidth; ++x) row[x][c] = values[static_cast<std::ptrdiff_t>(x) * pairs];
        }
    }
}

// Adds the lights' terms at every output texel, in double. A cluster above the normal's horizon enters through its
// moments (the cosine lobe: exact) or as one light at its mean direction (GGX); one that the horizon crosses
// enters member by member, as the filter would have summed its texels.
void addPointLights(const PointLights& lights, const FilterTables& tables, MutableRadianceView destination) {
    const bool cosine = tables.kernel.shape == ZonalKernel::Shape::ClampedCosine;
    for (int o = 0; o < tables.outHeight; ++o) {
        glm::vec3* row = destination.row(o);
        const glm::vec3* normals = tables.outDirections.data() + static_cast<std::ptrdiff_t>(o) * tables.outWidth;
        const double scale = tables.lightScale[static_cast<std::size_t>(o)];
        for (int x = 0; x < tables.outWidth; ++x) {
            const glm::dvec3 normal(normals[x]);
            glm::dvec3 sum(0.0);
            for (const PointLight& light : lights.lights) {
                const double c = glm::dot(normal, glm::dvec3(light.direction));
                if (c <= -light.sinRadius) continue;
                if (c >= light.sinRadius) {
                    if (cosine) {
                        for (int k = 0; k < 3; ++k) sum[k] += glm::dot(normal, glm::dvec3(light.moment[static_cast<std::size_t>(k)])) / kPi;
                    } else {
                        sum += kernelWeight(tables.kernel, c) * glm::dvec3(light.power);
                    }
                    continue;
                }
                for (int m = light.firstMember; m < light.firstMember + light.memberCount; ++m) {
                    const double weight = kernelWeight(tables.kernel, glm::dot(normal, glm::dvec3(lights.memberDirections[static_cast<std::size_t>(m)])));
                    sum += weight * glm::dvec3(lights.memberPower[static_cast<std::size_t>(m)]);
                }
            }
            row[x] += glm::vec3(sum * scale);
        }
    }
}

}  // namespace

void applyZonalFilter(const EquirectSpectrum& source, const ZonalKernel& kernel, MutableRadianceView destination) {
    applyZonalFilter(source, PointLights{}, kernel, destination);
}

void applyZonalFilter(const EquirectSpectrum& source, const PointLights& lights, const ZonalKernel& kernel,
                      MutableRadianceView destination) {
    if (destination.empty()) return;
    if (source.width <= 0 || source.height <= 0) {
        for (int y = 0; y < destination.height(); ++y) std::fill_n(destination.row(y), destination.width(), glm::vec3(0.0f));
        return;
    }
    int width = std::min(destination.width(), source.width);
    while (source.width % width != 0) --width;
    const FilterTables& tables = cachedTables(kernel, source.width, source.height, width, destination.height(), source.lanes);
    if (width == destination.width()) {
        filterAligned(source, tables, destination);
        if (!lights.empty()) addPointLights(lights, tables, destination);
        return;
    }
    RadianceImage aligned(width, destination.height());
    filterAligned(source, tables, aligned.view());
    if (!lights.empty()) addPointLights(lights, tables, aligned.view());
    equirect::resample(aligned.view(), destination);
}

}  // namespace glint
