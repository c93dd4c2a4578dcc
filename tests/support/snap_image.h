#pragma once
// What the CLI tests compare: the frame `glint snap UI` writes with the given options, read back, and whether two
// frames are the same to the byte.
#include <glint/ImageFile.h>

#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace glint::test {

// Snaps `ui` to cli/NAME.png with `options` (each starting with a space); an empty image, and a test failure
// naming what glint printed, when it does not exit 0 or the file cannot be read.
inline Rgba8Image snapImage(const std::string& ui, const std::string& name, const std::string& options) {
    const std::string out = outputPath("cli/" + name + ".png");
    const ProgramRun run = runGlint("snap " + ui + " -o " + out + options);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    Result<Rgba8Image> image = readImage8(out);
    EXPECT_TRUE(image) << image.error();
    return image ? std::move(image).value() : Rgba8Image{};
}

inline bool sameImage(const Rgba8Image& a, const Rgba8Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), sizeof(Rgba8) * static_cast<std::size_t>(a.width()) * a.height()) == 0;
}

}  // namespace glint::test
