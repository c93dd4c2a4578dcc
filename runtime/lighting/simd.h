#pragma once
// Run-time choice of the vector width for the hottest loops (the zonal filter, the lane FFT, the spectrum's
// transposes, the stitch). The build targets the x86-64 baseline (SSE2), where the machine that runs it may have
// wider registers; each such loop is written once, as an always-inline body over generic vectors, and compiled
// twice: for the baseline and, on x86-64, under target("avx2") (GLINT_TARGET_AVX2). The caller picks the copy by
// simd::wide() once per call. Neither copy contracts multiply-adds (no FMA), so both give the same bits.
namespace glint::simd {

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define GLINT_HAVE_AVX2_PATH 1
#define GLINT_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define GLINT_HAVE_AVX2_PATH 0
#define GLINT_TARGET_AVX2
#endif
#define GLINT_ALWAYS_INLINE inline __attribute__((always_inline))

// Whether the wide (AVX2) copies run: the CPU has AVX2, the build has the copies, GLINT_SIMD is not "default"
// in the environment at the first call, and no test forced the baseline.
bool wide();

// Tests run the baseline and the wide copies in one process: true forces the baseline, false returns to what the
// machine and the environment choose.
void forceBaseline(bool baseline);

}  // namespace glint::simd
