#include "lighting/equirect_spectrum.h"

#include "lighting/lane_fft.h"

#include <algorithm>

namespace glint {
namespace {

// Lanes per transform block: 32 lanes of a 256-point row (64 KiB of re and im) stay in the first-level cache.
constexpr int kBlockLanes = 32;

// Sums and differences of mirrored rows, four frequencies per register (EquirectSpectrum::mirroredRows).
void mirrorRows(EquirectSpectrum& spectrum) {
    const int height = spectrum.height, half = spectrum.halfHeight(), frequencies = spectrum.frequencies();
    spectrum.mirroredRows.assign(static_cast<std::size_t>(spectrum.frequencyBlocks()) * 2 * half * 6, FloatLanes{});
    for (int m = 0; m < frequencies; ++m) {
        const int block = m / kFloatLanes, lane = m % kFloatLanes;
        FloatLanes* sums = spectrum.mirroredRows.data() + static_cast<std::ptrdiff_t>(2 * block) * half * 6;
        FloatLanes* differences = sums + static_cast<std::ptrdiff_t>(half) * 6;
        for (int c = 0; c < 3; ++c) {
            const float* re = spectrum.real(m) + c * height;
            const float* im = spectrum.imaginary(m) + c * height;
            for (int s = 0; s < half; ++s) {
                const int partner = height - 1 - s;
                const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(s) * 6 + 2 * c;
                if (partner == s) {
                    sums[at][lane] = re[s];
                    sums[at + 1][lane] = im[s];
                    continue;
                }
                sums[at][lane] = re[s] + re[partner];
                sums[at + 1][lane] = im[s] + im[partner];
                differences[at][lane] = re[s] - re[partner];
                differences[at + 1][lane] = im[s] - im[partner];
            }
        }
    }
}

}  // namespace

void computeSpectrum(RadianceView map, EquirectSpectrum& out) {
    const int width = map.width();
    const int height = map.height();
    out.width = width;
    out.height = height;
    const int signals = 3 * height;  // signal c * height + s: channel c of row s
    const std::size_t values = static_cast<std::size_t>(out.frequencies()) * static_cast<std::size_t>(signals);
    out.re.resize(values);
    out.im.resize(values);
    if (map.empty()) {
        out.mirroredRows.clear();
        return;
    }

    // Two real rows per complex transform: signal l in the real part, signal l + pairs in the imaginary part.
    const int pairs = (signals + 1) / 2;
    const LaneFft fft(width);
    std::vector<float> re(static_cast<std::size_t>(width) * kBlockLanes), im(re.size());
    // Signal l is channel l / height of row l % height; a lane past the last signal reads a row of zeros.
    const std::vector<float> zeros(static_cast<std::size_t>(width) * 3, 0.0f);
    const auto signalStart = [&](int signal) {
        if (signal >= signals) return zeros.data();
        return &map.row(signal % height)[0][0] + signal / height;
    };
    std::vector<const float*> realRows(kBlockLanes), imaginaryRows(kBlockLanes);
    for (int first = 0; first < pairs; first += kBlockLanes) {
        const int lanes = std::min(kBlockLanes, pairs - first);
        for (int l = 0; l < lanes; ++l) {
            realRows[static_cast<std::size_t>(l)] = signalStart(first + l);
            imaginaryRows[static_cast<std::size_t>(l)] = signalStart(first + l + pairs);
        }
        // Column by column, so that the writes are contiguous; each lane reads its own row in order.
        for (int j = 0; j < width; ++j) {
            float* toRe = re.data() + static_cast<std::ptrdiff_t>(j) * lanes;
            float* toIm = im.data() + static_cast<std::ptrdiff_t>(j) * lanes;
            for (int l = 0; l < lanes; ++l) {
                toRe[l] = realRows[static_cast<std::size_t>(l)][3 * j];
                toIm[l] = imaginaryRows[static_cast<std::size_t>(l)][3 * j];
            }
        }
        fft.forward(re.data(), im.data(), lanes);
        // Z = X + iY with X, Y real: X_m = (Z_m + conj Z_-m) / 2, Y_m = (Z_m - conj Z_-m) / 2i.
        for (int m = 0; m < out.frequencies(); ++m) {
            const int mirrored = (width - m) % width;
            const float* zr = re.data() + static_cast<std::ptrdiff_t>(m) * lanes;
            const float* zi = im.data() + static_cast<std::ptrdiff_t>(m) * lanes;
            const float* wr = re.data() + static_cast<std::ptrdiff_t>(mirrored) * lanes;
            const float* wi = im.data() + static_cast<std::ptrdiff_t>(mirrored) * lanes;
            float* toRe = out.re.data() + static_cast<std::ptrdiff_t>(m) * signals;
            float* toIm = out.im.data() + static_cast<std::ptrdiff_t>(m) * signals;
            for (int l = 0; l < lanes; ++l) {
                toRe[first + l] = 0.5f * (zr[l] + wr[l]);
                toIm[first + l] = 0.5f * (zi[l] - wi[l]);
            }
            const int imaginaryLanes = std::min(lanes, signals - pairs - first);
            for (int l = 0; l < imaginaryLanes; ++l) {
                toRe[first + pairs + l] = 0.5f * (zi[l] + wi[l]);
                toIm[first + pairs + l] = -0.5f * (zr[l] - wr[l]);
            }
        }
    }
    mirrorRows(out);
}

}  // namespace glint
