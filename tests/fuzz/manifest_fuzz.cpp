// libFuzzer target for the frame set manifest reader; the work and the properties it checks are in
// manifest_fuzz_body.h.
#include "manifest_fuzz_body.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    glint::fuzz::fuzzManifestOnce(std::string(reinterpret_cast<const char*>(data), size));
    return 0;
}
