#pragma once
// Blocks of eight floats, the unit the zonal filter and its spectrum store frequencies in (one lane per
// frequency), and the vectors their loops run on. GCC and Clang compile arithmetic on generic vectors into one
// instruction per operation, for loops whose independent sums the vectoriser would not find on its own.
//
// The loops are written once over a vector type V: Lanes4 (SSE, the x86-64 baseline; NEON on ARM), which takes a
// block as two halves, or Lanes8 (AVX2, simd.h), which takes it whole. Each lane sees the same operations in the
// same order either way, so both give the same bits. Eight-lane vectors are not used without AVX: GCC lowers
// them to pairs of SSE operations through memory.
namespace glint {

inline constexpr int kFloatLanes = 8;
// One block in memory (32-byte aligned). Only loaded and stored through Lanes4 / Lanes8, never computed on.
struct alignas(32) FloatLanes {
    float lane[kFloatLanes];
    float& operator[](int i) { return lane[i]; }
    float operator[](int i) const { return lane[i]; }
};

using Lanes4 = float __attribute__((vector_size(16), may_alias));
using Lanes8 = float __attribute__((vector_size(32), may_alias));

template <class V>
inline constexpr int kLaneWidth = static_cast<int>(sizeof(V) / sizeof(float));

// Loads and stores of part `part` (kLaneWidth<V> lanes) of a block. Always inlined, like every function an 8-lane
// vector passes through, so none crosses a call (runtime/lighting/CMakeLists.txt, -Wno-psabi).
template <class V>
inline __attribute__((always_inline)) V loadLanes(const FloatLanes& block, int part) {
    return *reinterpret_cast<const V*>(block.lane + part * kLaneWidth<V>);
}
template <class V>
inline __attribute__((always_inline)) void storeLanes(FloatLanes& block, int part, V value) {
    *reinterpret_cast<V*>(block.lane + part * kLaneWidth<V>) = value;
}

}  // namespace glint
