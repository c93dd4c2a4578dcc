// libFuzzer target for the markup compiler; the work and the properties it checks are in markup_fuzz_body.h.
#include "markup_fuzz_body.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    glint::fuzz::fuzzMarkupOnce(std::string(reinterpret_cast<const char*>(data), size));
    return 0;
}
