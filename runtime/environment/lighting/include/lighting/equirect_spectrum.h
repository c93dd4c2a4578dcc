#pragma once
// The longitudinal Fourier series of every row of an equirect map. Filters whose kernel depends only on the angle
// between two directions (the cosine lobe, GGX with n = v = r) act on one row pair as a circular convolution in
// longitude, which this spectrum turns into a product per frequency (zonal_filter.h); SH9 reads its lowest three
// frequencies. One transform of the map serves every stage of a bake.
#include "lighting/float_lanes.h"

#include <glint/Image.h>

#include <glm/vec2.hpp>

#include <vector>

namespace glint {

// Row s, channel c, frequency m in [0, width / 2]: sum over columns j of L_j exp(-2 pi i m j / width).
// Column j lies at longitude 2 pi ((j + 0.5) / width - 0.5) (CONVENTIONS.md).
//
// Stored as the zonal filter reads it. The map's grid is symmetric about the equator, and so is every zonal
// kernel's weight between rows, so the filter works on the sum (parity 0) and the difference (parity 1) of rows
// s and height - 1 - s, s < halfHeight() (an odd height's middle row is paired with a row of zeros), with `lanes`
// consecutive frequencies in the lanes of one vector: [block][parity][s][c re, c im][lane]. `lanes` is the width
// of the filter's vectors on this machine (4, or 8 where the AVX2 copies run: simd.h), so that each of its
// loads is one block; the values do not depend on it.
struct EquirectSpectrum {
    int width = 0;
    int height = 0;
    int lanes = 4;
    std::vector<FloatLanes> storage;  // the floats, 32-byte aligned

    int frequencies() const { return width / 2 + 1; }
    int frequencyBlocks() const { return (frequencies() + lanes - 1) / lanes; }
    int halfHeight() const { return (height + 1) / 2; }
    std::size_t floats() const { return static_cast<std::size_t>(frequencyBlocks()) * 2 * halfHeight() * 6 * lanes; }
    const float* data() const { return storage.empty() ? nullptr : storage.front().lane; }
    // The 6 * halfHeight() vectors of one block and parity: [s][c re, c im][lane].
    const float* mirrored(int block, int parity) const {
        return data() + static_cast<std::ptrdiff_t>(2 * block + parity) * halfHeight() * 6 * lanes;
    }
    // Frequency m of one row and channel, (re, im), from its pair's sum and difference.
    glm::vec2 harmonic(int m, int channel, int row) const {
        const int upper = row < height - 1 - row ? row : height - 1 - row;
        const std::ptrdiff_t at = (static_cast<std::ptrdiff_t>(upper) * 6 + 2 * channel) * lanes + m % lanes;
        const float* sums = mirrored(m / lanes, 0) + at;
        const float* differences = mirrored(m / lanes, 1) + at;
        const float sign = row == upper ? 1.0f : -1.0f;
        return 0.5f * glm::vec2(sums[0] + sign * differences[0], sums[lanes] + sign * differences[lanes]);
    }
};

// Any size; a power-of-two width takes the fast path. `out`'s buffers are reused when the size is unchanged.
void computeSpectrum(RadianceView map, EquirectSpectrum& out);

}  // namespace glint
