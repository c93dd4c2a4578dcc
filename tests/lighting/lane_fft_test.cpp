// The lane FFT (lighting/lane_fft.h) against a direct DFT in double, and its two stage loops against each other:
// stages fused in pairs (when the lanes fill whole vectors) must give the bits of one stage at a time.
#include "lighting/src/lane_fft.h"

#include "reached_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

namespace glint {
namespace {

struct Signals {
    std::vector<float> re, im;
};

Signals randomSignals(int size, int lanes, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    Signals s{std::vector<float>(static_cast<std::size_t>(size) * lanes), {}};
    s.im.resize(s.re.size());
    for (std::size_t i = 0; i < s.re.size(); ++i) s.re[i] = value(random), s.im[i] = value(random);
    return s;
}

TEST(LaneFft, MatchesADirectTransformInDouble) {
    for (int size : {1, 2, 4, 8, 16, 32, 64, 128, 256, 12}) {
        for (int lanes : {1, 8, 9, 48}) {
            Signals s = randomSignals(size, lanes, static_cast<unsigned>(size * 100 + lanes));
            const Signals input = s;
            LaneFft(size).forward(s.re.data(), s.im.data(), lanes);
            double worst = 0.0;
            for (int l = 0; l < lanes; ++l) {
                for (int k = 0; k < size; ++k) {
                    double re = 0.0, im = 0.0;
                    for (int n = 0; n < size; ++n) {
                        const double angle = -2.0 * std::numbers::pi * k * n / size;
                        const double xr = input.re[static_cast<std::size_t>(n * lanes + l)];
                        const double xi = input.im[static_cast<std::size_t>(n * lanes + l)];
                        re += xr * std::cos(angle) - xi * std::sin(angle);
                        im += xr * std::sin(angle) + xi * std::cos(angle);
                    }
                    const std::size_t at = static_cast<std::size_t>(k * lanes + l);
                    worst = std::max({worst, std::abs(s.re[at] - re), std::abs(s.im[at] - im)});
                }
            }
            // Float rounding grows with log2(size) stages over values of about sqrt(size) in magnitude: reached
            // 3.8e-8 to 5.3e-8 times log2(size) sqrt(size) for powers of two (5.3e-6 at 256 points), 7.4e-8
            // for the direct DFT of 12 points.
            const double bound = test::boundForReached(5e-8 * std::max(1.0, std::log2(size)) * std::sqrt(size));
            EXPECT_LT(worst, bound) << size << " points, " << lanes << " lanes";
            if (lanes == 48) {
                std::printf("%3d points: largest difference from the double DFT %.2e (bound %.2e)\n", size, worst, bound);
            }
        }
    }
}

TEST(LaneFft, StagesFusedInPairsGiveTheBitsOfOneStageAtATime) {
    // 8 and 48 lanes fill whole vectors (pairs of stages); 9 and 49 do not (one stage at a time). Each lane's
    // result depends only on that lane, so the first 8 lanes must agree bit for bit.
    for (int size : {128, 256}) {  // an odd and an even count of stages
        for (const auto& [fusedLanes, singleLanes] : {std::pair{8, 9}, std::pair{48, 49}}) {
            const Signals source = randomSignals(size, singleLanes, 7u);
            Signals fused{std::vector<float>(static_cast<std::size_t>(size) * fusedLanes), {}};
            fused.im.resize(fused.re.size());
            for (int k = 0; k < size; ++k) {
                for (int l = 0; l < fusedLanes; ++l) {
                    fused.re[static_cast<std::size_t>(k * fusedLanes + l)] = source.re[static_cast<std::size_t>(k * singleLanes + l)];
                    fused.im[static_cast<std::size_t>(k * fusedLanes + l)] = source.im[static_cast<std::size_t>(k * singleLanes + l)];
                }
            }
            Signals single = source;
            const LaneFft fft(size);
            fft.forward(fused.re.data(), fused.im.data(), fusedLanes);
            fft.forward(single.re.data(), single.im.data(), singleLanes);
            int differing = 0;
            for (int k = 0; k < size; ++k) {
                for (int l = 0; l < fusedLanes; ++l) {
                    const float* a = &fused.re[static_cast<std::size_t>(k * fusedLanes + l)];
                    const float* b = &single.re[static_cast<std::size_t>(k * singleLanes + l)];
                    const float* c = &fused.im[static_cast<std::size_t>(k * fusedLanes + l)];
                    const float* d = &single.im[static_cast<std::size_t>(k * singleLanes + l)];
                    differing += std::memcmp(a, b, sizeof(float)) != 0 || std::memcmp(c, d, sizeof(float)) != 0;
                }
            }
            EXPECT_EQ(differing, 0) << size << " points, " << fusedLanes << " lanes";
        }
    }
}

TEST(LaneFft, InverseUndoesForwardUpToTheSize) {
    Signals s = randomSignals(256, 48, 3u);
    const Signals input = s;
    const LaneFft fft(256);
    fft.forward(s.re.data(), s.im.data(), 48);
    fft.inverse(s.re.data(), s.im.data(), 48);
    double worst = 0.0;
    for (std::size_t i = 0; i < s.re.size(); ++i) {
        worst = std::max({worst, std::abs(s.re[i] / 256.0 - input.re[i]), std::abs(s.im[i] / 256.0 - input.im[i])});
    }
    EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace glint
