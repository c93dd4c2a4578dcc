#pragma once
// Accuracy tests bound the error the code reaches, not the ceiling its design allows (docs/testing.md): each
// test states what it measured when the code last changed and fails past kReachedMargin times that, so that a
// regression of a few times fails while what rounding may move between compilers and vector paths passes. An
// error at the level of float rounding is bounded by a floor of that level instead.
#include <algorithm>

namespace glint::test {

inline constexpr double kReachedMargin = 3.0;

inline double boundForReached(double reached, double roundingFloor = 0.0) {
    return std::max(kReachedMargin * reached, roundingFloor);
}

}  // namespace glint::test
