#pragma once
// The longitudinal Fourier series of every row of an equirect map. Filters whose kernel depends only on the angle
// between two directions (the cosine lobe, GGX with n = v = r) act on one row pair as a circular convolution in
// longitude, which this spectrum turns into a product per frequency (zonal_filter.h); SH9 reads its lowest three
// frequencies. One transform of the map serves every stage of a bake.
#include <glint/Image.h>

#include <vector>

namespace glint {

// Row s, channel c, frequency m in [0, width / 2]: sum over columns j of L_j exp(-2 pi i m j / width).
// Column j lies at longitude 2 pi ((j + 0.5) / width - 0.5) (CONVENTIONS.md).
struct EquirectSpectrum {
    int width = 0;
    int height = 0;
    std::vector<float> re;  // [m][c][s], m < frequencies()
    std::vector<float> im;

    int frequencies() const { return width / 2 + 1; }
    // The 3 * height values of frequency m, channel-major: [c * height + s].
    const float* real(int m) const { return re.data() + static_cast<std::ptrdiff_t>(m) * 3 * height; }
    const float* imaginary(int m) const { return im.data() + static_cast<std::ptrdiff_t>(m) * 3 * height; }
};

// Any size; a power-of-two width takes the fast path. `out`'s buffers are reused when the size is unchanged.
void computeSpectrum(RadianceView map, EquirectSpectrum& out);

}  // namespace glint
