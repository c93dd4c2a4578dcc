#pragma once
// The inputs a fuzz target keeps (tests/fuzz/corpus/TARGET, its seeds, and tests/fuzz/regressions/TARGET, what it
// once broke), read back so that the normal suite replays them through the fuzzer's own body in every build.
#include "test_paths.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace glint::test {

struct FuzzInput {
    std::string name;   // the file name
    std::string bytes;  // its contents, unchanged
};

// Every file of `folder` (relative to the source tree) but its README.md, sorted by name; none for a folder that
// does not exist, as for a target that has found nothing yet.
inline std::vector<FuzzInput> fuzzInputs(const std::string& folder) {
    std::vector<FuzzInput> inputs;
    std::error_code ignored;
    const std::filesystem::path path = sourcePath(folder);
    if (!std::filesystem::is_directory(path, ignored)) return inputs;
    for (const auto& entry : std::filesystem::directory_iterator(path)) {
        if (entry.path().filename() == "README.md") continue;
        std::ifstream file(entry.path(), std::ios::binary);
        std::ostringstream bytes;
        bytes << file.rdbuf();
        inputs.push_back({entry.path().filename().string(), std::move(bytes).str()});
    }
    std::sort(inputs.begin(), inputs.end(), [](const FuzzInput& a, const FuzzInput& b) { return a.name < b.name; });
    return inputs;
}

}  // namespace glint::test
