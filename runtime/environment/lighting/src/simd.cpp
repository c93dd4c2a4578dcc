#include "lighting/simd.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

namespace glint::simd {
namespace {

Level detect() {
    Level highest = Level::Baseline;
#if GLINT_HAVE_AVX2_PATH
    if (__builtin_cpu_supports("avx2")) highest = Level::Avx2;
#endif
    if (const char* choice = std::getenv("GLINT_SIMD")) {
        if (std::strcmp(choice, "default") == 0 || std::strcmp(choice, "baseline") == 0) highest = Level::Baseline;
    }
    return highest;
}

std::atomic<int> capped{static_cast<int>(Level::Avx2)};

}  // namespace

Level level() {
    static const Level available = detect();
    return std::min(available, static_cast<Level>(capped.load(std::memory_order_relaxed)));
}

void cap(Level highest) { capped.store(static_cast<int>(highest), std::memory_order_relaxed); }

}  // namespace glint::simd
