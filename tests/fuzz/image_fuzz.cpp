// libFuzzer target for the image readers; the work and the properties it checks are in image_fuzz_body.h.
#include "image_fuzz_body.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    glint::fuzz::fuzzImageOnce({data, size});
    return 0;
}
