#include "lighting/zonal_filter.h"

#include "lighting/equirect.h"
#include "lighting/lane_fft.h"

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
struct Band {
    int sourceRow = 0;
    int firstOutputRow = 0;
    int count = 0;
    std::size_t offset = 0;  // into coefficients
};

struct FilterTables {
    ZonalKernel kernel;
    int sourceWidth = 0, sourceHeight = 0, outWidth = 0, outHeight = 0;
    int frequencies = 0;                 // harmonics 0 .. frequencies - 1 have bands
    std::vector<std::size_t> bandStart;  // per frequency, into bands; frequencies + 1 entries
    std::vector<Band> bands;
    std::vector<float> coefficients;     // kappa per band, output rows contiguous
    std::vector<float> phaseRe, phaseIm; // per frequency
    std::vector<float> rowScale;         // per output row: 1 / (Ws * weight sum) or 1 / Ws
    LaneFft inverse{1};
};

std::unique_ptr<FilterTables> buildTables(const ZonalKernel& kernel, int sourceWidth, int sourceHeight, int outWidth, int outHeight) {
    auto tables = std::make_unique<FilterTables>();
    tables->kernel = kernel;
    tables->sourceWidth = sourceWidth;
    tables->sourceHeight = sourceHeight;
    tables->outWidth = outWidth;
    tables->outHeight = outHeight;
    tables->inverse = LaneFft(outWidth);
    const int factor = sourceWidth / outWidth;
    const double shift = factor % 2 == 0 ? 0.5 : 0.0;
    const int harmonics = sourceWidth / 2 + 1;

    // kappa[(o * harmonics + m) * Hs + s]; the zeroth harmonic summed in double, it sets the normalisation.
    std::vector<float> kappa(static_cast<std::size_t>(outHeight) * harmonics * sourceHeight);
    std::vector<double> mean(static_cast<std::size_t>(outHeight) * sourceHeight);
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
            mean[static_cast<std::size_t>(o) * sourceHeight + s] = sum;
            weightSum += sum;
        }
        forward.forward(re.data(), im.data(), sourceHeight);
        for (int m = 0; m < harmonics; ++m) {
            // kappa_m = Ghat_m exp(-2 pi i m e / Ws), real.
            const double angle = 2.0 * kPi * m * shift / sourceWidth;
            const float c = static_cast<float>(std::cos(angle)), sn = static_cast<float>(std::sin(angle));
            for (int s = 0; s < sourceHeight; ++s) {
                const std::size_t from = static_cast<std::size_t>(m) * sourceHeight + s;
                kappa[(static_cast<std::size_t>(o) * harmonics + m) * sourceHeight + s] =
                    m == 0 ? static_cast<float>(mean[static_cast<std::size_t>(o) * sourceHeight + s]) : re[from] * c + im[from] * sn;
            }
        }
        rowWeights.push_back(weightSum);
        const bool normalise = kernel.shape == ZonalKernel::Shape::Ggx;
        tables->rowScale.push_back(static_cast<float>(1.0 / (sourceWidth * (normalise ? std::max(weightSum, 1e-300) : 1.0))));
    }

    // Per harmonic and source row, the run of output rows where the harmonic is kept.
    tables->bandStart.push_back(0);
    for (int m = 0; m < harmonics; ++m) {
        for (int s = 0; s < sourceHeight; ++s) {
            int first = -1, last = -1;
            for (int o = 0; o < outHeight; ++o) {
                const double zeroth = mean[static_cast<std::size_t>(o) * sourceHeight + s];
                const float value = kappa[(static_cast<std::size_t>(o) * harmonics + m) * sourceHeight + s];
                if (!(zeroth > 0.0) || std::abs(value) < kDroppedHarmonic * rowWeights[static_cast<std::size_t>(o)]) continue;
                if (first < 0) first = o;
                last = o;
            }
            if (first < 0) continue;
            Band band{s, first, last - first + 1, tables->coefficients.size()};
            for (int o = first; o <= last; ++o) {
                tables->coefficients.push_back(kappa[(static_cast<std::size_t>(o) * harmonics + m) * sourceHeight + s]);
            }
            tables->bands.push_back(band);
        }
        tables->bandStart.push_back(tables->bands.size());
        if (tables->bandStart[static_cast<std::size_t>(m) + 1] > tables->bandStart[static_cast<std::size_t>(m)]) tables->frequencies = m + 1;
        const double angle = 2.0 * kPi * m * 0.5 * (factor - 1) / sourceWidth;
        tables->phaseRe.push_back(static_cast<float>(std::cos(angle)));
        tables->phaseIm.push_back(static_cast<float>(std::sin(angle)));
    }
    return tables;
}

const FilterTables& cachedTables(const ZonalKernel& kernel, int sourceWidth, int sourceHeight, int outWidth, int outHeight) {
    static std::mutex mutex;
    static std::vector<std::unique_ptr<FilterTables>> cache;
    std::lock_guard lock(mutex);
    for (const auto& tables : cache) {
        if (tables->kernel == kernel && tables->sourceWidth == sourceWidth && tables->sourceHeight == sourceHeight &&
            tables->outWidth == outWidth && tables->outHeight == outHeight) {
            return *tables;
        }
    }
    cache.push_back(buildTables(kernel, sourceWidth, sourceHeight, outWidth, outHeight));
    return *cache.back();
}

// Per-thread buffers, so that a bake allocates nothing once warm.
struct Workspace {
    std::vector<float> accumulator;  // [channel][re, im][output row] of one harmonic
    std::vector<float> re, im;       // output spectra, [frequency][lane]
};

// accumulator[c][part][o] += kappa[o] * spectrum[c][part] over one band: the inner loop of every zonal filter.
void accumulateBand(const float* __restrict kappa, int count, float r0, float i0, float r1, float i1, float r2, float i2,
                    float* __restrict a0r, float* __restrict a0i, float* __restrict a1r, float* __restrict a1i,
                    float* __restrict a2r, float* __restrict a2i) {
    for (int i = 0; i < count; ++i) {
        const float k = kappa[i];
        a0r[i] += k * r0;
        a0i[i] += k * i0;
        a1r[i] += k * r1;
        a1i[i] += k * i1;
        a2r[i] += k * r2;
        a2i[i] += k * i2;
    }
}

void filterAligned(const EquirectSpectrum& source, const FilterTables& tables, MutableRadianceView destination) {
    thread_local Workspace workspace;
    const int outWidth = tables.outWidth, outHeight = tables.outHeight, sourceHeight = tables.sourceHeight;
    const int signals = 3 * outHeight;  // c * Ho + o
    const int pairs = (signals + 1) / 2;  // two real output rows per complex inverse transform
    workspace.accumulator.resize(static_cast<std::size_t>(6) * outHeight);
    workspace.re.assign(static_cast<std::size_t>(outWidth) * pairs, 0.0f);
    workspace.im.assign(workspace.re.size(), 0.0f);
    float* zRe = workspace.re.data();
    float* zIm = workspace.im.data();
    const auto add = [&](int signal, int q, float vr, float vi) {
        const bool real = signal < pairs;
        const std::size_t at = static_cast<std::size_t>(q) * pairs + static_cast<std::size_t>(real ? signal : signal - pairs);
        zRe[at] += real ? vr : -vi;  // the imaginary-part signal enters as i v
        zIm[at] += real ? vi : vr;
    };

    const int frequencies = std::min(tables.frequencies, source.frequencies());
    for (int m = 0; m < frequencies; ++m) {
        float* accumulator = workspace.accumulator.data();
        std::fill(workspace.accumulator.begin(), workspace.accumulator.end(), 0.0f);
        const float* lr = source.real(m);
        const float* li = source.imaginary(m);
        for (std::size_t b = tables.bandStart[static_cast<std::size_t>(m)]; b < tables.bandStart[static_cast<std::size_t>(m) + 1]; ++b) {
            const Band& band = tables.bands[b];
            const int s = band.sourceRow;
            const float r0 = lr[s], r1 = lr[sourceHeight + s], r2 = lr[2 * sourceHeight + s];
            const float i0 = li[s], i1 = li[sourceHeight + s], i2 = li[2 * sourceHeight + s];
            float* rows = accumulator + band.firstOutputRow;
            accumulateBand(tables.coefficients.data() + band.offset, band.count, r0, i0, r1, i1, r2, i2, rows, rows + outHeight,
                           rows + 2 * outHeight, rows + 3 * outHeight, rows + 4 * outHeight, rows + 5 * outHeight);
        }
        // Shift to the output columns, then fold: harmonic m lands on m mod Wo, its conjugate (-m) on -m mod Wo.
        const float pr = tables.phaseRe[static_cast<std::size_t>(m)], pi = tables.phaseIm[static_cast<std::size_t>(m)];
        const int q = m % outWidth;
        const bool conjugateToo = m > 0 && 2 * m < source.width;
        const int mirrored = (outWidth - q) % outWidth;
        for (int c = 0; c < 3; ++c) {
            const float* ar = accumulator + 2 * c * outHeight;
            const float* ai = ar + outHeight;
            for (int o = 0; o < outHeight; ++o) {
                const float br = ar[o] * pr - ai[o] * pi;
                const float bi = ar[o] * pi + ai[o] * pr;
                add(c * outHeight + o, q, br, bi);
                if (conjugateToo) add(c * outHeight + o, mirrored, br, -bi);
            }
        }
    }
    tables.inverse.inverse(zRe, zIm, pairs);
    for (int o = 0; o < outHeight; ++o) {
        glm::vec3* row = destination.row(o);
        const float scale = tables.rowScale[static_cast<std::size_t>(o)];
        for (int c = 0; c < 3; ++c) {
            const int signal = c * outHeight + o;
            const bool real = signal < pairs;
            const float* values = (real ? zRe : zIm) + (real ? signal : signal - pairs);
            // Rounding leaves tiny negatives where every weight is zero; radiance is never negative.
            for (int x = 0; x < outWidth; ++x) row[x][c] = std::max(values[static_cast<std::ptrdiff_t>(x) * pairs] * scale, 0.0f);
        }
    }
}

}  // namespace

void applyZonalFilter(const EquirectSpectrum& source, const ZonalKernel& kernel, MutableRadianceView destination) {
    if (destination.empty()) return;
    if (source.width <= 0 || source.height <= 0) {
        for (int y = 0; y < destination.height(); ++y) std::fill_n(destination.row(y), destination.width(), glm::vec3(0.0f));
        return;
    }
    int width = std::min(destination.width(), source.width);
    while (source.width % width != 0) --width;
    const FilterTables& tables = cachedTables(kernel, source.width, source.height, width, destination.height());
    if (width == destination.width()) {
        filterAligned(source, tables, destination);
        return;
    }
    RadianceImage aligned(width, destination.height());
    filterAligned(source, tables, aligned.view());
    equirect::resample(aligned.view(), destination);
}

}  // namespace glint
