#include "install/loaded_object.h"

#include <dlfcn.h>
#include <link.h>

#include <system_error>

namespace glint {

std::filesystem::path loadedObject() {
    Dl_info info{};
    link_map* map = nullptr;
    std::filesystem::path object = "/proc/self/exe";  // the main program has no name in its link map
    if (dladdr1(reinterpret_cast<void*>(&loadedObject), &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) != 0 &&
        map != nullptr && map->l_name != nullptr && *map->l_name != '\0') {
        object = map->l_name;
    }
    std::error_code error;
    std::filesystem::path resolved = std::filesystem::canonical(object, error);
    return error ? std::filesystem::path() : resolved;
}

}  // namespace glint
