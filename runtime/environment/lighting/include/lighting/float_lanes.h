#pragma once
// The vectors of the zonal filter and its spectrum (one lane per frequency). GCC and Clang compile arithmetic on
// generic vectors into one instruction per operation, for loops whose independent sums the vectoriser would not
// find on its own.
//
// The loops are written once over a vector type V: Lanes4 (SSE, the x86-64 baseline; NEON on ARM) or Lanes8
// (AVX2, simd.h), and the spectrum holds blocks of as many frequencies as V has lanes. Each lane sees the same
// operations in the same order whichever it is, so both give the same bits. Vectors wider than the target's
// registers are never used: GCC lowers them to narrower operations through memory.
namespace glint {

inline constexpr int kFloatLanes = 8;  // the widest vector
// Storage for vectors of up to kFloatLanes floats: 32-byte aligned, read and written as floats.
struct alignas(32) FloatLanes {
    float lane[kFloatLanes];
};

using Lanes4 = float __attribute__((vector_size(16)));
using Lanes8 = float __attribute__((vector_size(32)));

template <class V>
inline constexpr int kLaneWidth = static_cast<int>(sizeof(V) / sizeof(float));

// A load of kLaneWidth<V> floats (through memcpy, which compiles to one vector move and keeps the floats'
// aliasing rules). Always inlined, like every function a wide vector passes through, so none crosses a call
// (runtime/environment/lighting/CMakeLists.txt, -Wno-psabi).
template <class V>
inline __attribute__((always_inline)) V loadFloats(const float* from) {
    V value;
    __builtin_memcpy(&value, from, sizeof(V));
    return value;
}

// The matching store.
template <class V>
inline __attribute__((always_inline)) void storeFloats(float* to, V value) {
    __builtin_memcpy(to, &value, sizeof(V));
}

}  // namespace glint
