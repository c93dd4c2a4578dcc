#pragma once
// How many times, and how many bytes, the program has allocated with operator new so far: allocation_count.cpp
// replaces the global operator new to count (malloc, which OpenCV allocates with, is left alone).
#include <cstddef>

namespace glint::bench {

struct AllocationCount {
    std::size_t calls = 0;
    std::size_t bytes = 0;
};
AllocationCount allocationsSoFar();

}  // namespace glint::bench
