#include "text/asset_directory.h"

#include "install/loaded_object.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace glint {
namespace {

namespace fs = std::filesystem;

bool inside(const fs::path& path, const fs::path& directory) {
    std::error_code error;
    const fs::path resolved = fs::canonical(directory, error);
    if (error) return false;
    const auto [end, unused] = std::mismatch(resolved.begin(), resolved.end(), path.begin(), path.end());
    return end == resolved.end();
}

bool holdsAssets(const fs::path& directory) {
    std::error_code error;
    return fs::is_regular_file(directory / kDefaultFontFile, error);
}

AssetDirectory find() {
    AssetDirectory found;
    auto take = [&found](const fs::path& candidate) {
        const std::string normal = candidate.lexically_normal().string();
        if (!found.path.empty() || std::ranges::find(found.searched, normal) != found.searched.end()) return;
        found.searched.push_back(normal);
        if (holdsAssets(candidate)) found.path = normal;
    };
    const char* fromEnvironment = std::getenv("GLINT_ASSET_DIR");
    const bool environmentSet = fromEnvironment != nullptr && *fromEnvironment != '\0';
    if (environmentSet) take(fromEnvironment);

    // An installed copy keeps the layout of the install, wherever the prefix was put: share/glint lies at the same
    // relative path from the library (lib/) or the program (bin/) in every prefix.
    const fs::path object = loadedObject();
    if (!object.empty()) {
        take(object.parent_path() / GLINT_ASSET_DIR_FROM_LIBDIR);
        take(object.parent_path() / GLINT_ASSET_DIR_FROM_BINDIR);
    }
    // The source tree is for the build's own programs and tests; an installed copy must not depend on it.
    const bool inBuildTree = !object.empty() && inside(object, GLINT_BUILD_DIR);
    take(inBuildTree ? GLINT_SOURCE_ASSET_DIR : GLINT_INSTALLED_ASSET_DIR);

    if (environmentSet && found.path != found.searched.front()) {
        std::error_code error;
        const std::string problem = fs::is_directory(fromEnvironment, error)
                                        ? std::string("which has no ") + kDefaultFontFile
                                        : std::string("which does not exist");
        const std::string outcome =
            found.path.empty() ? "no other asset folder has it either" : "using '" + found.path + "' instead";
        std::fprintf(stderr, "glint: GLINT_ASSET_DIR is '%s', %s; %s\n", fromEnvironment, problem.c_str(),
                     outcome.c_str());
    }
    return found;
}

}  // namespace

const AssetDirectory& assetDirectory() {
    static const AssetDirectory directory = find();
    return directory;
}

}  // namespace glint
