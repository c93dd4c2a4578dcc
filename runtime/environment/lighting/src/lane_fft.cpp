#include "lane_fft.h"

#include "lighting/float_lanes.h"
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

// Two successive radix-2 stages, of lengths 2h and 4h, in one pass over the data: each group of four elements
// h apart takes the first stage's two butterflies and then the second's, with the twiddles the separate stages
// use. Every element sees the same operations in the same order as in two passes, so the bits are those of the
// radix-2 loop; the data is read and written half as often. Explicit vectors of V over the lanes (the
// vectoriser leaves this loop scalar); `lanes` must be a multiple of V's width.
template <class V>
GLINT_ALWAYS_INLINE void fusedStages(float* re, float* im, int lanes, float sign, int size, int h, const float* cosines,
                                     const float* sines) {
    constexpr int width = kLaneWidth<V>;
    const int firstStep = size / (2 * h), secondStep = size / (4 * h);
    const auto at = [lanes](float* data, int k) { return data + static_cast<std::ptrdiff_t>(k) * lanes; };
    for (int start = 0; start < size; start += 4 * h) {
        for (int k = 0; k < h; ++k) {
            const float w1r = cosines[k * firstStep], w1i = sign * sines[k * firstStep];
            const float w2r = cosines[k * secondStep], w2i = sign * sines[k * secondStep];
            const float w3r = cosines[(k + h) * secondStep], w3i = sign * sines[(k + h) * secondStep];
            float* r0 = at(re, start + k);
            float* i0 = at(im, start + k);
            float* r1 = at(re, start + k + h);
            float* i1 = at(im, start + k + h);
            float* r2 = at(re, start + k + 2 * h);
            float* i2 = at(im, start + k + 2 * h);
            float* r3 = at(re, start + k + 3 * h);
            float* i3 = at(im, start + k + 3 * h);
            for (int l = 0; l < lanes; l += width) {
                const V x0r = loadFloats<V>(r0 + l), x0i = loadFloats<V>(i0 + l);
                const V x1r = loadFloats<V>(r1 + l), x1i = loadFloats<V>(i1 + l);
                const V x2r = loadFloats<V>(r2 + l), x2i = loadFloats<V>(i2 + l);
                const V x3r = loadFloats<V>(r3 + l), x3i = loadFloats<V>(i3 + l);
                // The first stage: (x0, x1) and (x2, x3), twiddle w1.
                const V t1r = w1r * x1r - w1i * x1i, t1i = w1r * x1i + w1i * x1r;
                const V t3r = w1r * x3r - w1i * x3i, t3i = w1r * x3i + w1i * x3r;
                const V b1r = x0r - t1r, b1i = x0i - t1i, b0r = x0r + t1r, b0i = x0i + t1i;
                const V b3r = x2r - t3r, b3i = x2i - t3i, b2r = x2r + t3r, b2i = x2i + t3i;
                // The second: (b0, b2) with w2 and (b1, b3) with w3.
                const V ur = w2r * b2r - w2i * b2i, ui = w2r * b2i + w2i * b2r;
                const V vr = w3r * b3r - w3i * b3i, vi = w3r * b3i + w3i * b3r;
                storeFloats(r2 + l, b0r - ur), storeFloats(i2 + l, b0i - ui);
                storeFloats(r0 + l, b0r + ur), storeFloats(i0 + l, b0i + ui);
                storeFloats(r3 + l, b1r - vr), storeFloats(i3 + l, b1i - vi);
                storeFloats(r1 + l, b1r + vr), storeFloats(i1 + l, b1i + vi);
            }
        }
    }
}

// The radix-2 transform; its butterflies are loops over the lanes, which the vectoriser widens to the target's
// registers: compiled once for the baseline and once for AVX2 (simd.h), the same operations per lane in each.
// Where the lanes fill whole vectors, stages go two at a time (fusedStages).
template <class V>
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
    const auto stage = [&](int length) {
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
    };
    if (lanes % kLaneWidth<V> != 0) {
        for (int length = 2; length <= size; length <<= 1) stage(length);
        return;
    }
    int stages = 0;
    while ((1 << stages) < size) ++stages;
    int length = 2;
    if (stages % 2 == 1) stage(length), length = 4;  // an odd count: the first stage alone, the rest in pairs
    for (; length < size; length <<= 2) fusedStages<V>(re, im, lanes, sign, size, length / 2, cosines, sines);
}

void radix2Baseline(float* re, float* im, int lanes, float sign, int size, const int* bitReversed, const float* cosines,
                    const float* sines) {
    radix2<Lanes4>(re, im, lanes, sign, size, bitReversed, cosines, sines);
}

#if GLINT_HAVE_AVX2_PATH
GLINT_TARGET_AVX2 void radix2Wide(float* re, float* im, int lanes, float sign, int size, const int* bitReversed,
                                  const float* cosines, const float* sines) {
    radix2<Lanes8>(re, im, lanes, sign, size, bitReversed, cosines, sines);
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
