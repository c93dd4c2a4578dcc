#pragma once
// Where tests find the project's files and write what a person should look at.
#include <filesystem>
#include <string>

namespace glint::test {

inline std::string sourcePath(const std::string& relative) { return std::string(GLINT_SOURCE_DIR) + "/" + relative; }

// A folder under the build tree for images and reports of this test binary; created on first use.
inline std::string outputPath(const std::string& relative) {
    const std::filesystem::path path = std::filesystem::path(GLINT_TEST_OUTPUT_DIR) / relative;
    std::filesystem::create_directories(path.parent_path());
    return path.string();
}

}  // namespace glint::test
