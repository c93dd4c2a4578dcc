#pragma once
// What the viewer watches for live editing: a set of files, each by its modification time and size, so that an
// edit, a file replaced by a rename (as editors and sed -i save) and a file that appears or goes are all seen.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace glint::cli {

class FileWatch {
public:
    // Watches `files` from now on, as they are now.
    void watch(const std::vector<std::string>& files);
    // The watched files that changed since watch() or the last call, in the order they were given.
    std::vector<std::string> changed();

private:
    struct Stamp {
        std::filesystem::file_time_type modified{};
        std::uintmax_t size = 0;
        bool exists = false;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stampOf(const std::string& path);
    std::vector<std::pair<std::string, Stamp>> files_;
};

}  // namespace glint::cli
