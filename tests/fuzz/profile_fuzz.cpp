// libFuzzer target for the camera profile reader; the work and the properties it checks are in
// profile_fuzz_body.h.
#include "profile_fuzz_body.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    glint::fuzz::fuzzProfileOnce(std::string(reinterpret_cast<const char*>(data), size));
    return 0;
}
