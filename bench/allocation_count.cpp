// The replaced global operator new of allocation_count.h, in a file of its own so that no caller inlines the
// pair and mistakes the free for a mismatched delete.
#include "allocation_count.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> calls{0}, bytes{0};
}  // namespace

namespace glint::bench {
AllocationCount allocationsSoFar() { return {calls.load(), bytes.load()}; }
}  // namespace glint::bench

void* operator new(std::size_t size) {
    ++calls;
    bytes += size;
    if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
    throw std::bad_alloc();
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
