#pragma once
#include "test_paths.h"

#include <string>

namespace glint::testing {

inline std::string probe(const char* name = "studio_small_03_256.hdr") { return test::sourcePath("assets/probes/") + name; }
// A small, fast rig for tests: 64x48 cameras, 128x64 maps.
inline std::string smallVirtual(const std::string& extra = "") {
    return "virtual:" + probe() + "?size=64x48&map=128" + (extra.empty() ? "" : "&" + extra);
}

}  // namespace glint::testing
