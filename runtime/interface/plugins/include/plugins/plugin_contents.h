#pragma once
// What a Plugin holds, and how its entry point's registration is collected into it.
#include <glint/Plugin.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

struct Plugin::Contents {
    std::string name;
    std::string path;
    std::vector<WidgetType> widgetTypes;
    std::vector<std::string> materials;
    std::vector<std::pair<std::string, std::string>> sampleData;
    std::vector<std::pair<std::string, Handler>> handlers;
    std::vector<std::string> warnings;
    // The library file as it was when loaded, to tell a rebuilt one.
    std::filesystem::file_time_type modified{};
    std::uintmax_t size = 0;
};

// GLINT_ABI_VERSION's number as MAJOR.MINOR: 100 is "1.0", 1 is "0.1".
std::string abiVersionName(int abi);

// Runs `registration` into fresh contents; fails with the first thing it registered wrong, `where` naming the
// plugin ("plugin 'meters' (lib/meters.so)").
Result<Plugin::Contents> collectRegistration(const std::function<void(PluginRegistrar&)>& registration,
                                             const std::string& where);

}  // namespace glint
