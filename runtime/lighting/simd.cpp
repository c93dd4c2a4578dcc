#include "lighting/simd.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace glint::simd {
namespace {

bool detect() {
    if (const char* choice = std::getenv("GLINT_SIMD"); choice && std::strcmp(choice, "default") == 0) return false;
#if GLINT_HAVE_AVX2_PATH
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

std::atomic<bool> forced{false};

}  // namespace

bool wide() {
    static const bool available = detect();
    return available && !forced.load(std::memory_order_relaxed);
}

void forceBaseline(bool baseline) { forced.store(baseline, std::memory_order_relaxed); }

}  // namespace glint::simd
