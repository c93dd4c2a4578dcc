#include "lighting/lane_fft.h"

#include "lighting/simd.h"

#include <cmath>
#include <algorithm>
#include <numbers>
#include <utility>

namespace glint {

LaneFft::LaneFft(int size) : size_(size < 1 ? 1 : size) {
    powerOfTwo_ = (size_ & (size_ - 1)) == 0;
    for (int k = 0; k < size_; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / size_;
        cos_.push_back(static_cast<float>(std::cos(angle)));
        sin_.push_back(static_cast<float>(std::sin(angle)));
    }
    if (!powerOfTwo_) return;
    int bits = 0;
    while ((1 << bits) < size_) ++bits;
    bitReversed_.resize(static_cast<std::size_t>(size_));
    for (int k = 0; k < size_; ++k) {
        int reversed = 0;
        for (int b = 0; b < bits; ++b) reversed |= ((k >> b) & 1) << (bits - 1 - b);
        bitReversed_[static_cast<std::size_t>(k)] = reversed;
    }
}

namespace {

// The radix-2 transform; its butterflies are loops over the lanes, which the vectoriser widens to the target's
// registers: compiled once for the baseline and once for AVX2 (simd.h), the same operations per lane in each.
GLINT_ALWAYS_INLINE void radix2(float* re, float* im, int lanes, float sign, int size, const int* bitReversed,
                                const float* cosines, const float* sines) {
    const auto at = [lanes](float* data, int k) { return data + static_cast<std::ptrdiff_t>(k) * lanes; };
    for (int k = 0; k < size; ++k) {
        const int partner = bitReversed[k];
        if (partner <= k) continue;
        float* __restrict aRe = at(re, k);
        float* __restrict bRe = at(re, partner);
        float* __restrict aIm = at(im, k);
        float* __restrict bIm = at(im, partner);
        for (int l = 0; l < lanes; ++l) {
            const float r = aRe[l], i = aIm[l];
            aRe[l] = bRe[l], aIm[l] = bIm[l];
            bRe[l] = r, bIm[l] = i;
        }
    }
    // Iterative Cooley-Tukey (decimation in time) after the bit-reversal permutation.
    for (int length = 2; length <= size; length <<= 1) {
        const int half = length / 2;
        const int step = size / length;
        for (int start = 0; start < size; start += length) {
            for (int k = 0; k < half; ++k) {
                const float wr = cosines[k * step];
                const float wi = sign * sines[k * step];
                float* __restrict aRe = at(re, start + k);
                float* __restrict aIm = at(im, start + k);
                float* __restrict bRe = at(re, start + k + half);
                float* __restrict bIm = at(im, start + k + half);
                for (int l = 0; l < lanes; ++l) {
                    const float tr = wr * bRe[l] - wi * bIm[l];
                    const float ti = wr * bIm[l] + wi * bRe[l];
                    bRe[l] = aRe[l] - tr;
                    bIm[l] = aIm[l] - ti;
                    aRe[l] += tr;
                    aIm[l] += ti;
                }
            }
        }
    }
}

void radix2Baseline(float* re, float* im, int lanes, float sign, int size, const int* bitReversed, const float* cosines,
                    const float* sines) {
    radix2(re, im, lanes, sign, size, bitReversed, cosines, sines);
}

#if GLINT_HAVE_AVX2_PATH
GLINT_TARGET_AVX2 void radix2Wide(float* re, float* im, int lanes, float sign, int size, const int* bitReversed,
                                  const float* cosines, const float* sines) {
    radix2(re, im, lanes, sign, size, bitReversed, cosines, sines);
}
#endif

}  // namespace

void LaneFft::transform(float* re, float* im, int lanes, float sign) const {
    if (!powerOfTwo_) {
        direct(re, im, lanes, sign);
        return;
    }
#if GLINT_HAVE_AVX2_PATH
    if (simd::wide()) {
        radix2Wide(re, im, lanes, sign, size_, bitReversed_.data(), cos_.data(), sin_.data());
        return;
    }
#endif
    radix2Baseline(re, im, lanes, sign, size_, bitReversed_.data(), cos_.data(), sin_.data());
}

// Sizes that are not powers of two only come from unusual map sizes (tools, tests): a plain O(n^2) transform.
void LaneFft::direct(float* re, float* im, int lanes, float sign) const {
    const std::size_t count = static_cast<std::size_t>(size_) * static_cast<std::size_t>(lanes);
    std::vector<float> outRe(count, 0.0f), outIm(count, 0.0f);
    for (int k = 0; k < size_; ++k) {
        float* __restrict toRe = outRe.data() + static_cast<std::ptrdiff_t>(k) * lanes;
        float* __restrict toIm = outIm.data() + static_cast<std::ptrdiff_t>(k) * lanes;
        for (int n = 0; n < size_; ++n) {
            const auto index = static_cast<std::size_t>((static_cast<long long>(k) * n) % size_);
            const float wr = cos_[index];
            const float wi = sign * sin_[index];
            const float* __restrict fromRe = re + static_cast<std::ptrdiff_t>(n) * lanes;
            const float* __restrict fromIm = im + static_cast<std::ptrdiff_t>(n) * lanes;
            for (int l = 0; l < lanes; ++l) {
                toRe[l] += wr * fromRe[l] - wi * fromIm[l];
                toIm[l] += wr * fromIm[l] + wi * fromRe[l];
            }
        }
    }
    std::copy(outRe.begin(), outRe.end(), re);
    std::copy(outIm.begin(), outIm.end(), im);
}

}  // namespace glint
