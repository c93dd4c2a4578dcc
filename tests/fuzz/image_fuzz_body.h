#pragma once
// One fuzz input through both image readers: the environment loader (.hdr, .exr, .png and the rest OpenCV
// decodes, checked for NaN, Inf and negative radiance) and the 8-bit reader behind UI images. Besides crashes and
// sanitizer reports it checks that an image either fails with an error naming its file or comes out non-empty
// with finite, non-negative radiance. Shared by the libFuzzer target (image_fuzz.cpp) and the test that
// replays kept inputs.
#include "tests/fuzz/fuzz_check.h"

#include "io/png_image.h"
#include "lighting/environment_image.h"

#include <cmath>
#include <cstdint>
#include <span>

namespace glint::fuzz {

inline void fuzzImageOnce(std::span<const std::uint8_t> bytes) {
    const Result<RadianceImage> environment = decodeEnvironmentImage(bytes, "fuzz.img");
    if (environment) {
        const RadianceImage& image = environment.value();
        check(image.width() > 0 && image.height() > 0, "a decoded environment has pixels");
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                const glm::vec3 radiance = image.at(x, y);
                for (int c = 0; c < 3; ++c) {
                    check(std::isfinite(radiance[c]) && radiance[c] >= 0.0f, "radiance is finite and non-negative");
                }
            }
        }
    } else {
        check(environment.error().find("'fuzz.img'") != std::string::npos, "the environment error names the file");
    }

    const Result<Rgba8Image> image8 = decodeImage8(bytes, "fuzz.img");
    if (image8) {
        check(image8.value().width() > 0 && image8.value().height() > 0, "a decoded 8-bit image has pixels");
    } else {
        check(image8.error().find("'fuzz.img'") != std::string::npos, "the 8-bit image error names the file");
    }
}

}  // namespace glint::fuzz
