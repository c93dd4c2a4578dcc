#pragma once
// The properties a fuzz body checks besides crashes and sanitizer reports: a broken one aborts, so that libFuzzer
// keeps the input and a replaying test dies on it.
#include <cstdio>
#include <cstdlib>

namespace glint::fuzz {

inline void check(bool property, const char* what) {
    if (property) return;
    std::fprintf(stderr, "property violated: %s\n", what);
    std::abort();
}

}  // namespace glint::fuzz
