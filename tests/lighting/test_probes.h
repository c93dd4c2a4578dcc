#pragma once
// The shipped 256x128 copies of the Poly Haven probes (assets/probes/README.md) and a loader that fails the
// test with the loader's message.
#include "lighting/environment_image.h"

#include <gtest/gtest.h>

#include <array>
#include <string>

namespace glint::testing {

struct Probe {
    const char* name;
    const char* file;
};

inline constexpr std::array<Probe, 3> kProbes{{
    {"studio_small_03", "studio_small_03_256.hdr"},
    {"st_fagans_interior", "st_fagans_interior_256.hdr"},
    {"venice_sunset", "venice_sunset_256.hdr"},
}};

inline std::string probePath(const Probe& probe) { return std::string(GLINT_SOURCE_DIR "/assets/probes/") + probe.file; }

inline RadianceImage loadProbe(const Probe& probe) {
    Result<RadianceImage> loaded = loadEnvironmentImage(probePath(probe));
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error());
    return loaded.ok() ? std::move(loaded).value() : RadianceImage(256, 128);
}

}  // namespace glint::testing
