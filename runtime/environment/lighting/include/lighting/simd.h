#pragma once
// Run-time choice of the vector width for the hottest loops (the zonal filter, the lane FFT, the stitch). The
// build targets the x86-64 baseline (SSE2), where the machine that runs it may have wider registers; each such
// loop is written once, as an always-inline body over generic vectors, and compiled for the baseline and, on
// x86-64, under target("avx2") (GLINT_TARGET_AVX2). The caller picks the copy by simd::level() once per call.
// No copy contracts multiply-adds (no FMA) or reorders a lane's sums, so all give the same bits.
namespace glint::simd {

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define GLINT_HAVE_AVX2_PATH 1
#define GLINT_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define GLINT_HAVE_AVX2_PATH 0
#define GLINT_TARGET_AVX2
#endif
#define GLINT_ALWAYS_INLINE inline __attribute__((always_inline))

enum class Level { Baseline = 0, Avx2 = 1 };

// The widest copies that run: what the CPU has and the build compiled, capped by GLINT_SIMD in the environment
// at the first call ("default" or "baseline": the baseline; "avx2": at most AVX2) and by cap().
Level level();
inline bool wide() { return level() >= Level::Avx2; }

// Tests run every copy in one process: the level is at most `highest` until the next call (the widest level
// lifts the cap).
void cap(Level highest);
inline void forceBaseline(bool baseline) { cap(baseline ? Level::Baseline : Level::Avx2); }

}  // namespace glint::simd
