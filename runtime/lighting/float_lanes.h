#pragma once
// Four floats in one vector register (SSE on x86-64, NEON on ARM). GCC and Clang compile arithmetic on it into
// one instruction per operation, for loops whose independent sums the vectoriser would not find on its own:
// the zonal filter keeps its running sums over source rows in such registers, one lane per frequency.

namespace glint {

inline constexpr int kFloatLanes = 4;
using FloatLanes = float __attribute__((vector_size(kFloatLanes * sizeof(float))));

}  // namespace glint
