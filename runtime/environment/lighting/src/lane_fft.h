#pragma once
// Discrete Fourier transforms of many equal-length signals at once. Element k of lane l lives at
// data[k * lanes + l], so every butterfly is a loop over lanes: contiguous, branch-free, vectorised by the
// compiler. The equirect filters transform all rows and channels of a map in one call this way.
#include <vector>

namespace glint {

class LaneFft {
public:
    // Any size >= 1: radix 2 when it is a power of two, otherwise a direct O(size^2) transform.
    explicit LaneFft(int size);
    int size() const { return size_; }

    // In place, unnormalised: X_k = sum_n x_n exp(-+ 2 pi i k n / size) (forward -, inverse +).
    void forward(float* re, float* im, int lanes) const { transform(re, im, lanes, -1.0f); }
    void inverse(float* re, float* im, int lanes) const { transform(re, im, lanes, 1.0f); }

private:
    void transform(float* re, float* im, int lanes, float sign) const;
    void direct(float* re, float* im, int lanes, float sign) const;

    int size_ = 1;
    bool powerOfTwo_ = true;
    std::vector<int> bitReversed_;
    std::vector<float> cos_, sin_;  // cos, sin of 2 pi k / size, k < size
};

}  // namespace glint
