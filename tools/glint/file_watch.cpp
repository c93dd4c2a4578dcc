#include "file_watch.h"

namespace glint::cli {

FileWatch::Stamp FileWatch::stampOf(const std::string& path) {
    std::error_code error;
    Stamp stamp;
    stamp.modified = std::filesystem::last_write_time(path, error);
    if (error) return {};
    stamp.exists = true;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error) stamp.size = size;  // a folder has none
    return stamp;
}

void FileWatch::watch(const std::vector<std::string>& files) {
    files_.clear();
    for (const std::string& file : files) files_.emplace_back(file, stampOf(file));
}

std::vector<std::string> FileWatch::changed() {
    std::vector<std::string> changed;
    for (auto& [file, stamp] : files_) {
        const Stamp now = stampOf(file);
        if (now == stamp) continue;
        stamp = now;
        changed.push_back(file);
    }
    return changed;
}

}  // namespace glint::cli
