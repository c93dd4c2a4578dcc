#pragma once
// One fuzz input through the camera profile reader (cv::FileStorage YAML, XML or JSON). Besides crashes and
// sanitizer reports it checks that a profile either fails with an error naming its file or gives an inverse
// response the pipeline can use: finite, non-decreasing, from 0..1 with code 255 at 1.
// Shared by the libFuzzer target (profile_fuzz.cpp) and the test that replays kept inputs.
#include "tests/fuzz/fuzz_check.h"

#include "camera/response.h"

#include <cmath>
#include <string>

namespace glint::fuzz {

inline void fuzzProfileOnce(const std::string& text) {
    const Result<camera::ResponseProfile> profile = camera::parseResponseProfile(text, "fuzz.yml");
    if (!profile) {
        check(profile.error().find("'fuzz.yml'") != std::string::npos, "the error names the file");
        return;
    }
    for (int channel = 0; channel < 3; ++channel) {
        const auto& table = profile.value().response.channel(channel);
        check(table[camera::kCodes - 1] == 1.0f, "code 255 maps to 1");
        for (int code = 0; code < camera::kCodes; ++code) {
            const float value = table[static_cast<std::size_t>(code)];
            check(std::isfinite(value) && value >= 0.0f && value <= 1.0f, "the response lies in 0..1");
            if (code > 0) check(value >= table[static_cast<std::size_t>(code - 1)], "the response never decreases");
        }
    }
}

}  // namespace glint::fuzz
