#include "lighting/equirect_spectrum.h"

#include "lane_fft.h"
#include "lighting/simd.h"

#include <algorithm>
#include <array>

namespace glint {
namespace {

// Lanes per transform block: the three channels of 16 row pairs, so that a block holds whole pixels (the
// gather copies a pixel's three channels at once) and fills whole AVX2 registers. 32 and 24 lanes measured the
// same.
constexpr int kBlockLanes = 48;

}  // namespace

void computeSpectrum(RadianceView map, EquirectSpectrum& out) {
    const int width = map.width();
    const int height = map.height();
    out.width = width;
    out.height = height;
    out.lanes = simd::wide() ? 8 : 4;
    const int half = out.halfHeight(), lanesPerBlock = out.lanes;
    out.storage.resize((out.floats() + kFloatLanes - 1) / kFloatLanes);
    if (map.empty()) return;
    float* const spectrum = out.storage.front().lane;
    // The last block's lanes past the last frequency stay zero.
    std::fill_n(spectrum + out.floats() - static_cast<std::size_t>(2 * half * 6 * lanesPerBlock),
                2 * half * 6 * lanesPerBlock, 0.0f);

    // One complex transform per mirrored row pair and channel, lane l = 3 s + c: row s in the real part, row
    // height - 1 - s in the imaginary part, so that their sum and difference come out of the same lane.
    const int pairs = 3 * half;
    // Per thread and kept while the width stays, so that a bake's transform neither allocates nor evaluates its
    // twiddle factors again.
    thread_local LaneFft fft(1);
    thread_local std::vector<float> re, im;
    if (fft.size() != width) fft = LaneFft(width);
    re.resize(static_cast<std::size_t>(width) * kBlockLanes);
    im.resize(re.size());
    thread_local std::vector<glm::vec3> zeros;
    zeros.assign(static_cast<std::size_t>(width), glm::vec3(0.0f));
    std::array<const glm::vec3*, kBlockLanes / 3> realRows{}, imaginaryRows{};
    for (int first = 0; first < pairs; first += kBlockLanes) {
        const int lanes = std::min(kBlockLanes, pairs - first);
        // Column by column, so that the writes are contiguous: a pixel's three channels to three consecutive
        // lanes; each row pair is read in order.
        const int rowPairs = lanes / 3;
        for (int pair = 0; pair < rowPairs; ++pair) {
            const int s = first / 3 + pair, partner = height - 1 - s;
            realRows[static_cast<std::size_t>(pair)] = map.row(s);
            imaginaryRows[static_cast<std::size_t>(pair)] = partner == s ? zeros.data() : map.row(partner);
        }
        for (int j = 0; j < width; ++j) {
            float* toRe = re.data() + static_cast<std::ptrdiff_t>(j) * lanes;
            float* toIm = im.data() + static_cast<std::ptrdiff_t>(j) * lanes;
            for (int pair = 0; pair < rowPairs; ++pair) {
                const glm::vec3 a = realRows[static_cast<std::size_t>(pair)][j];
                const glm::vec3 b = imaginaryRows[static_cast<std::size_t>(pair)][j];
                toRe[3 * pair] = a.x, toRe[3 * pair + 1] = a.y, toRe[3 * pair + 2] = a.z;
                toIm[3 * pair] = b.x, toIm[3 * pair + 1] = b.y, toIm[3 * pair + 2] = b.z;
            }
        }
        fft.forward(re.data(), im.data(), lanes);
        // Z = X + iY with X, Y real: X_m = (Z_m + conj Z_-m) / 2, Y_m = (Z_m - conj Z_-m) / 2i; the pair's sum is
        // X + Y, its difference X - Y. Lane l's (c re, c im) are registers 2 l and 2 l + 1 of its block.
        for (int m = 0; m < out.frequencies(); ++m) {
            const int mirrored = (width - m) % width;
            const float* zr = re.data() + static_cast<std::ptrdiff_t>(m) * lanes;
            const float* zi = im.data() + static_cast<std::ptrdiff_t>(m) * lanes;
            const float* wr = re.data() + static_cast<std::ptrdiff_t>(mirrored) * lanes;
            const float* wi = im.data() + static_cast<std::ptrdiff_t>(mirrored) * lanes;
            const int lane = m % lanesPerBlock;
            float* sums = spectrum + (static_cast<std::ptrdiff_t>(2 * (m / lanesPerBlock)) * half * 6 + 2 * first) * lanesPerBlock + lane;
            float* differences = sums + static_cast<std::ptrdiff_t>(half) * 6 * lanesPerBlock;
            for (int l = 0; l < lanes; ++l) {
                const float xr = 0.5f * (zr[l] + wr[l]), xi = 0.5f * (zi[l] - wi[l]);
                const float yr = 0.5f * (zi[l] + wi[l]), yi = -0.5f * (zr[l] - wr[l]);
                sums[2 * l * lanesPerBlock] = xr + yr;
                sums[(2 * l + 1) * lanesPerBlock] = xi + yi;
                differences[2 * l * lanesPerBlock] = xr - yr;
                differences[(2 * l + 1) * lanesPerBlock] = xi - yi;
            }
        }
    }
}

}  // namespace glint
